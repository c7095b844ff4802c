#include "benchmark/video/episode_recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "benchmark/video/removal_cameras.h"
#include "core/error.h"

namespace rummage {

std::optional<OptionProblem> RecorderOptions::Problem() const {
  if (std::optional<OptionProblem> problem = video.Problem()) return problem;
  // Room for the camera views above the belief panel and its labels.
  if (video.width < 64) return OptionProblem{"width", "video frames must be at least 64 pixels wide"};
  if (video.height < 96) return OptionProblem{"height", "video frames must be at least 96 pixels high"};
  if (!(look_hold_s >= 0.0 && look_hold_s <= 10.0)) return OptionProblem{"look_hold_s", "look hold must be in [0, 10] s"};
  if (!(end_hold_s >= 0.0 && end_hold_s <= 10.0)) return OptionProblem{"end_hold_s", "end hold must be in [0, 10] s"};
  return std::nullopt;
}

EpisodeRecorder::EpisodeRecorder(VideoScene& scene, const Catalog& catalog, const RecorderOptions& options,
                                 const std::string& path, std::function<std::string(const EpisodeResult&)> final_name)
    : scene_(scene),
      options_(options),
      final_name_(std::move(final_name)),
      panel_(catalog),
      clock_(options.video.fps),
      catalog_(catalog) {
  ThrowIfProblem(options_.Problem(), path);
  canvas_ = std::make_unique<FrameCanvas>(scene.model(), options_.video.width, options_.video.height);
  writer_ = std::make_unique<VideoWriter>(path, options_.video);
}

EpisodeRecorder::EpisodeRecorder(std::unique_ptr<VideoScene> scene, const Catalog& catalog,
                                 const RecorderOptions& options, const std::string& path,
                                 std::function<std::string(const EpisodeResult&)> final_name)
    : EpisodeRecorder(*scene, catalog, options, path, std::move(final_name)) {
  owned_scene_ = std::move(scene);
}

EpisodeRecorder::~EpisodeRecorder() = default;

void EpisodeRecorder::OnEpisodeStart(const SearchContext& context) {
  std::vector<ContainerGeometry> geometry;
  for (int c = 0; c < context.world.num_containers(); ++c) geometry.push_back(context.world.container(c));
  layout_ = RecorderLayout::Make(options_.video.width, options_.video.height, options_.cameras, geometry,
                                 canvas_->text_height());
  panel_.Start(geometry, layout_, context.belief);
  const mjrRect& last = layout_.views.back();
  overview_ = OverviewCamera(scene_.model(), scene_.data(), static_cast<double>(last.width) / last.height);
  clock_.Start(scene_.data()->time);
  belief_ = &context.belief;
  action_text_ = "looking into every container";
  started_ = true;
  dirty_ = true;
  EmitDue();
}

void EpisodeRecorder::OnDecision(const SearchContext& context, const Decision& decision) {
  if (!started_) return;
  panel_.SetPredictions(decision.p_target);
  int chosen = -1;
  if (decision.status == Decision::Status::kGiveUp) {
    action_text_ = "gives up: " + decision.reason;
  } else if (decision.action.kind == Action::Kind::kLook) {
    chosen = decision.action.container;
    action_text_ = fmt::format("look #{} into {}", looks_ + 1, panel_.ContainerName(chosen));
  } else if (const SeenObject* o = context.belief.Find(decision.action.object)) {
    chosen = o->container;
    const std::string type = o->type >= 0 && o->type < static_cast<int>(catalog_.size())
                                 ? catalog_.type(static_cast<size_t>(o->type)).name
                                 : "object";
    action_text_ = fmt::format("remove #{} {} from {}", moved_ + 1, type, panel_.ContainerName(o->container));
  } else {
    action_text_ = fmt::format("remove object {} (not seen)", decision.action.object);
  }
  panel_.Choose(chosen);
  if (chosen >= 0 && chosen < panel_.size()) view_container_ = chosen;
  const bool removal = decision.status == Decision::Status::kAct && decision.action.kind == Action::Kind::kRemove;
  removing_ = removal ? decision.action.object : -1;
  removal_overview_.reset();
  grasp_pixels_.clear();
  dirty_ = true;
}

void EpisodeRecorder::OnStep(const Action& action, const StepResult& result) {
  if (!started_) return;
  if (!result.ok) {
    removing_ = -1;
    action_text_ += " - refused";
    dirty_ = true;
    return;
  }
  const bool look = action.kind == Action::Kind::kLook;
  const int c = look ? action.container : panel_.chosen();
  const bool known = c >= 0 && c < panel_.size();
  if (known) view_container_ = c;
  if (look) {
    action_text_ = fmt::format("look #{} into {}", ++looks_, panel_.ContainerName(action.container));
  } else {
    scene_.Replay(action, result, 1.0 / options_.video.fps, [this](double seconds) { Advance(seconds); });
    ++moved_;
    if (!grasp_pixels_.empty()) strip_.Keep(grasp_pixels_, canvas_->width(), canvas_->height());
    grasp_pixels_.clear();
  }
  removing_ = -1;  // the views go back to where the looks have them, to show what the removal revealed
  if (known) panel_.UpdateMap(*belief_, c);  // the belief has taken the step in: show what it revealed
  Advance(look ? options_.look_hold_s : 0.0);
  if (!options_.strip_grasps) KeepForStrip();
}

void EpisodeRecorder::OnPhysicsFrame(const PhysicsFrame& frame) {
  if (!started_) return;
  clock_.SimulatedTo(frame.sim_time);
  dirty_ = true;
  EmitDue();
}

void EpisodeRecorder::OnEpisodeEnd(const EpisodeResult& result) {
  if (!started_) return;
  end_text_ = fmt::format("{}: {} moved", EpisodeStatusName(result.status), moved_);
  panel_.Choose(-1);
  Advance(options_.end_hold_s);
  KeepForStrip();
  writer_->FinishAs(final_name_ ? final_name_(result) : writer_->path());
}

void EpisodeRecorder::Advance(double seconds) {
  clock_.Advance(seconds);
  dirty_ = true;
  EmitDue();
}

void EpisodeRecorder::EmitDue() {
  while (clock_.Due(writer_->frames())) {
    if (dirty_) Render();
    writer_->AddFrame(canvas_->pixels().data(), 3 * canvas_->width(), true);
  }
}

void EpisodeRecorder::AimCameras() {
  head_camera_ = FixedCamera(scene_.ViewCamera(view_container_));
  overview_camera_ = overview_;
  focus_ = removing_ >= 0 ? scene_.FocusOn(removing_) : std::nullopt;
  const std::optional<RemovalFocus>& focus = focus_;
  if (!focus) return;
  if (focus->eye) head_camera_ = HeadTowardsHand(scene_.model(), *focus);
  if (!removal_overview_ || (focus->hand && !removal_overview_has_hand_)) {
    const mjrRect& last = layout_.views.back();
    removal_overview_ = BesideOpening(scene_.model(), *focus, static_cast<double>(last.width) / last.height);
    removal_overview_has_hand_ = focus->hand.has_value();
  }
  overview_camera_ = *removal_overview_;
}

void EpisodeRecorder::Render() {
  dirty_ = false;
  AimCameras();
  const std::vector<mjrRect>& views = layout_.views;
  const bool head_first = options_.cameras != RecorderCameras::kOverview;
  for (size_t v = 0; v < views.size(); ++v) {
    const bool head = head_first && v == 0;
    canvas_->DrawView(scene_.data(), head ? head_camera_ : overview_camera_, views[v]);
  }
  panel_.Draw(*canvas_);
  const mjrRect& first = views.front();
  const mjrRect& last = views.back();
  if (end_text_.empty()) {
    canvas_->Text(first, mjGRID_TOPLEFT, action_text_);
  } else {
    canvas_->Text(first, mjGRID_TOPLEFT, end_text_, "", true);
  }
  canvas_->Text(last, mjGRID_TOPRIGHT, "moved\ntime", fmt::format("{}\n{:.1f} s", moved_, scene_.data()->time));
  const std::vector<uint8_t>& pixels = canvas_->Read();
  if (frame_hook_) frame_hook_(pixels);
  if (options_.keep_strip && options_.strip_grasps && focus_ && focus_->hand) {
    const double distance = (*focus_->hand - focus_->object).norm();
    if (grasp_pixels_.empty() || distance < grasp_distance_) {
      grasp_pixels_ = pixels;
      grasp_distance_ = distance;
    }
  }
}

void EpisodeRecorder::KeepForStrip() {
  if (!options_.keep_strip) return;
  if (dirty_) Render();  // the state as it is now, not the last frame that was due
  strip_.Keep(canvas_->pixels(), canvas_->width(), canvas_->height());
}

RgbImage EpisodeRecorder::Strip(int n) const { return strip_.Strip(n); }
RgbImage EpisodeRecorder::Strip(const std::vector<size_t>& picks) const { return strip_.Strip(picks); }

}  // namespace rummage
