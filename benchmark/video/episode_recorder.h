// Records an episode as an MP4 video (an EpisodeObserver): camera views of the scene above the belief panel
// (belief_panel.h), and text saying what the robot does. Its parts: the panel, the clock that says which frames are
// due (frame_clock.h), and the strip of kept frames (strip_builder.h).
//
// Time: a frame every 1/fps of episode time. Physics frames advance it by the simulated time they cover, so a
// removal's motion is visible; a kinematic replay advances it while it animates a removal; a look takes no
// simulated time and is shown for look_hold_s; the end is shown for end_hold_s. A frame is rendered only when
// something changed since the last one (held frames are encoded again, not rendered again).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "benchmark/video/belief_panel.h"
#include "benchmark/video/frame_canvas.h"
#include "benchmark/video/frame_clock.h"
#include "benchmark/video/strip_builder.h"
#include "benchmark/video/video_scene.h"
#include "env/media/png_image.h"
#include "env/media/video_writer.h"
#include "inference/catalog.h"
#include "planners/episode.h"
#include "planners/episode_observer.h"

namespace rummage {

struct RecorderOptions {
  VideoOptions video;  // the whole frame's size, frame rate and quality
  RecorderCameras cameras = RecorderCameras::kBoth;
  double look_hold_s = 0.5;  // how long each look is shown, in [0, 10]
  double end_hold_s = 1.0;   // how long the end is shown, in [0, 10]
  bool keep_strip = false;   // keep a half-size frame per step for Strip() (memory grows with the episode)
  // With keep_strip: keep, instead of the frame after each step, the frame of each removal a hand makes in which the
  // hand came nearest the object (and the end's frame), so that the strip shows the manipulation.
  bool strip_grasps = false;
  std::optional<OptionProblem> Problem() const;  // the first bad field, by its name here (video's by theirs)
};

class EpisodeRecorder final : public EpisodeObserver {
 public:
  // Writes to path (through its temporary name, see VideoWriter). final_name, if given, names the finished file
  // from the episode's result (e.g. by its status); otherwise the video is finished as path. The scene and catalog
  // must outlive the recorder. Throws InputError for invalid options or an unwritable path, before any frame.
  EpisodeRecorder(VideoScene& scene, const Catalog& catalog, const RecorderOptions& options, const std::string& path,
                  std::function<std::string(const EpisodeResult&)> final_name = {});
  // The same, owning its scene.
  EpisodeRecorder(std::unique_ptr<VideoScene> scene, const Catalog& catalog, const RecorderOptions& options,
                  const std::string& path, std::function<std::string(const EpisodeResult&)> final_name = {});
  ~EpisodeRecorder() override;

  void OnEpisodeStart(const SearchContext& context) override;
  void OnDecision(const SearchContext& context, const Decision& decision) override;
  void OnStep(const Action& action, const StepResult& result) override;
  void OnPhysicsFrame(const PhysicsFrame& frame) override;
  void OnEpisodeEnd(const EpisodeResult& result) override;

  const RecorderLayout& layout() const { return layout_; }
  const VideoWriter& writer() const { return *writer_; }
  // The last rendered frame, RGB24 bottom row first.
  const std::vector<uint8_t>& last_frame() const { return canvas_->pixels(); }
  // Called with every rendered frame (tests look at frames during a removal).
  void set_frame_hook(std::function<void(const std::vector<uint8_t>&)> hook) { frame_hook_ = std::move(hook); }
  // The cameras of the last rendered frame (removal_cameras.h says where they look during a removal).
  const mjvCamera& head_camera() const { return head_camera_; }
  const mjvCamera& overview_camera() const { return overview_camera_; }
  // Up to n frames of the episode side by side (one kept after each step, then evenly picked, the last included),
  // each at half the video's size: the README's strip.
  RgbImage Strip(int n) const;
  // The kept frames `picks` (indices: the frame after each step in order, then the end's) side by side; indices
  // past the last frame are left out.
  RgbImage Strip(const std::vector<size_t>& picks) const;
  size_t kept_frames() const { return strip_.size(); }

 private:
  void Advance(double seconds);
  void EmitDue();
  void Render();
  void AimCameras();  // head_camera_ and overview_camera_ for the frame about to be drawn
  void KeepForStrip();  // a half-size copy of the frame as the episode stands now

  std::unique_ptr<VideoScene> owned_scene_;
  VideoScene& scene_;
  RecorderOptions options_;
  std::function<std::string(const EpisodeResult&)> final_name_;
  std::unique_ptr<FrameCanvas> canvas_;
  std::unique_ptr<VideoWriter> writer_;
  std::function<void(const std::vector<uint8_t>&)> frame_hook_;
  RecorderLayout layout_;
  BeliefPanel panel_;
  FrameClock clock_;
  StripBuilder strip_;
  const Catalog& catalog_;
  mjvCamera overview_{};  // of the whole row, for looks
  mjvCamera head_camera_{}, overview_camera_{};
  int removing_ = -1;  // the object being taken out, from its decision to its step's end
  // The overview beside the opening, placed once per removal: when the removal starts, again once its hand moves.
  std::optional<mjvCamera> removal_overview_;
  bool removal_overview_has_hand_ = false;
  std::optional<RemovalFocus> focus_;  // of the frame being drawn, during a removal
  // strip_grasps: this removal's rendered frame with the hand nearest the object, and that distance.
  std::vector<uint8_t> grasp_pixels_;
  double grasp_distance_ = 0.0;
  SearchBelief* belief_ = nullptr;  // the episode's, from its start to its end
  bool dirty_ = true, started_ = false;
  int looks_ = 0, moved_ = 0, view_container_ = 0;
  std::string action_text_, end_text_;
};

}  // namespace rummage
