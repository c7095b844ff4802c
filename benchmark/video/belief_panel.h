// The belief panel under a video's camera views, drawn as in the paper's Fig. 6: one column per container with a
// bar of the policy's P(target in c) (the chosen container framed, its bar highlighted) and a top view of the
// belief (unobserved space grey, observed-free space light, detected objects as their footprints in their catalog
// colours), and where every part of the frame goes (RecorderLayout).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

#include "benchmark/video/frame_canvas.h"
#include "core/enum_names.h"
#include "inference/catalog.h"
#include "inference/container.h"
#include "planners/search_belief.h"

namespace rummage {

enum class RecorderCameras { kHead, kOverview, kBoth };
constexpr EnumName<RecorderCameras> kRecorderCameraNames[] = {
    {RecorderCameras::kHead, "head"}, {RecorderCameras::kOverview, "overview"}, {RecorderCameras::kBoth, "both"}};
// "head", "overview", "both"; false for another name.
bool ParseRecorderCameras(const std::string& name, RecorderCameras* cameras);

// Where the frame's parts are (pixels, origin bottom left, as OpenGL draws).
struct RecorderLayout {
  std::vector<mjrRect> views;   // one or two camera views, left to right
  mjrRect panel{};              // the belief panel under the views
  std::vector<mjrRect> bars;    // container c's bar slot: P = 1 fills it, from its bottom
  std::vector<mjrRect> maps;    // container c's top view (x across, depth upwards, the opening at the bottom)
  std::vector<mjrRect> columns; // container c's column (the highlight frames it)
  std::vector<mjrRect> labels;  // where container c's P is written, under its bar and map
  // text_height: the labels' font height in pixels (FrameCanvas::text_height()); each column keeps room for one.
  static RecorderLayout Make(int width, int height, RecorderCameras cameras,
                             const std::vector<ContainerGeometry>& containers, int text_height);
};

// The panel's colours.
constexpr Rgb kBarColour{0.25f, 0.60f, 1.00f}, kChosenBarColour{1.00f, 0.60f, 0.10f};
constexpr Rgb kPanelColour{0.10f, 0.10f, 0.12f}, kBarSlotColour{0.22f, 0.22f, 0.25f};
constexpr Rgb kUnobservedColour{0.45f, 0.45f, 0.45f}, kObservedFreeColour{0.88f, 0.88f, 0.85f};

class BeliefPanel {
 public:
  explicit BeliefPanel(const Catalog& catalog) : catalog_(catalog) {}  // the catalog must outlive the panel

  // A new episode's containers, drawn where layout says; every container's map taken from belief.
  void Start(const std::vector<ContainerGeometry>& containers, const RecorderLayout& layout, SearchBelief& belief);
  // Container c's top view as the belief has it now.
  void UpdateMap(SearchBelief& belief, int c);
  // The last decision's P(target in c) per container; another length (none given) shows no bars.
  void SetPredictions(const std::vector<double>& p_target);
  void Choose(int c) { chosen_ = c; }  // the container the decision is about, -1: none
  int chosen() const { return chosen_; }
  int size() const { return static_cast<int>(views_.size()); }
  std::string ContainerName(int c) const;  // its geometry's name, or "container c"
  void Draw(FrameCanvas& canvas) const;

 private:
  struct ContainerView {
    int nx = 0, ny = 0;
    std::vector<uint8_t> unobserved;  // column (i, j) has unobserved space
    std::vector<std::pair<Box3, Rgb>> objects;
    double p = -1.0;  // the last decision's P(target in c); < 0 when the policy gave none
  };

  const Catalog& catalog_;
  std::vector<ContainerGeometry> geometry_;
  RecorderLayout layout_;
  std::vector<ContainerView> views_;
  int chosen_ = -1;
};

}  // namespace rummage
