#include "benchmark/video/episode_recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rummage {

bool ParseRecorderCameras(const std::string& name, RecorderCameras* cameras) {
  return ParseIn(kRecorderCameraNames, name, cameras);
}

std::optional<OptionProblem> RecorderOptions::Problem() const {
  if (std::optional<OptionProblem> problem = video.Problem()) return problem;
  // Room for the camera views above the belief panel and its labels.
  if (video.width < 64) return OptionProblem{"width", "video frames must be at least 64 pixels wide"};
  if (video.height < 96) return OptionProblem{"height", "video frames must be at least 96 pixels high"};
  if (!(look_hold_s >= 0.0 && look_hold_s <= 10.0)) return OptionProblem{"look_hold_s", "look hold must be in [0, 10] s"};
  if (!(end_hold_s >= 0.0 && end_hold_s <= 10.0)) return OptionProblem{"end_hold_s", "end hold must be in [0, 10] s"};
  return std::nullopt;
}

namespace {

// The panel's height: 30 % of the frame, even, and room for a label and a bar above it.
int PanelHeight(int height, int label_h) { return std::max(2 * ((label_h + 25) / 2 + 1), 2 * (height * 3 / 20)); }

}  // namespace

RecorderLayout RecorderLayout::Make(int width, int height, RecorderCameras cameras,
                                    const std::vector<ContainerGeometry>& containers, int text_height) {
  RecorderLayout layout;
  // mjr_overlay pads its text block by about half a line above and below.
  const int label_h = 2 * text_height;
  const int panel_h = PanelHeight(height, label_h), view_h = height - panel_h;
  if (cameras == RecorderCameras::kBoth) {
    layout.views = {{0, panel_h, width / 2, view_h}, {width / 2, panel_h, width - width / 2, view_h}};
  } else {
    layout.views = {{0, panel_h, width, view_h}};
  }
  layout.panel = {0, 0, width, panel_h};
  const int n = std::max<int>(1, static_cast<int>(containers.size()));
  const int column_w = width / n, margin = 3;
  for (int c = 0; c < static_cast<int>(containers.size()); ++c) {
    const int x0 = c * column_w, w = c + 1 == n ? width - x0 : column_w;
    layout.columns.push_back({x0, 0, w, panel_h});
    layout.labels.push_back({x0, 0, w, label_h});
    const int bar_w = std::max(3, w / 6), top = panel_h - margin, bottom = label_h;
    layout.bars.push_back({x0 + margin, bottom, bar_w, top - bottom});
    // The top view fills the rest of the column, its aspect kept.
    const int area_x = x0 + 2 * margin + bar_w, area_w = std::max(1, w - bar_w - 3 * margin);
    const int area_h = std::max(1, top - bottom);
    const auto& in = containers[static_cast<size_t>(c)].interior;
    const double scale = std::min(area_w / std::max(in[0], 1e-9), area_h / std::max(in[1], 1e-9));
    const int map_w = std::max(1, static_cast<int>(in[0] * scale)), map_h = std::max(1, static_cast<int>(in[1] * scale));
    layout.maps.push_back({area_x + (area_w - map_w) / 2, bottom + (area_h - map_h) / 2, map_w, map_h});
  }
  return layout;
}

struct EpisodeRecorder::ContainerView {
  int nx = 0, ny = 0;
  std::vector<uint8_t> unobserved;  // column (i, j) has unobserved space
  std::vector<std::pair<Box3, Rgb>> objects;
  double p = -1.0;  // the last decision's P(target in c); < 0 when the policy gave none
};

EpisodeRecorder::EpisodeRecorder(VideoScene& scene, const Catalog& catalog, const RecorderOptions& options,
                                 const std::string& path, std::function<std::string(const EpisodeResult&)> final_name)
    : scene_(scene), catalog_(catalog), options_(options), final_name_(std::move(final_name)) {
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

std::string EpisodeRecorder::ContainerName(int c) const {
  const bool known = c >= 0 && c < static_cast<int>(geometry_.size());
  return known && !geometry_[static_cast<size_t>(c)].name.empty() ? geometry_[static_cast<size_t>(c)].name
                                                                   : "container " + std::to_string(c);
}

void EpisodeRecorder::UpdateMap(SearchBelief& belief, int c) {
  ContainerView& view = containers_[static_cast<size_t>(c)];
  const OccupancyGrid grid = belief.container(c).space().ToGrid();
  const auto& cells = grid.cells();
  view.nx = cells[0];
  view.ny = cells[1];
  view.unobserved.assign(static_cast<size_t>(view.nx) * static_cast<size_t>(view.ny), 0);
  for (int k = 0; k < cells[2]; ++k) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int i = 0; i < cells[0]; ++i) {
        if (grid.at(i, j, k) == CellState::kUnknown) view.unobserved[static_cast<size_t>(i + view.nx * j)] = 1;
      }
    }
  }
  view.objects.clear();
  for (const SeenObject* o : belief.PresentIn(c)) {
    Rgb colour{0.8f, 0.2f, 0.8f};
    if (o->type >= 0 && o->type < static_cast<int>(catalog_.size())) {
      const auto& rgb = catalog_.type(static_cast<size_t>(o->type)).color;
      colour = {static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2])};
    }
    view.objects.emplace_back(o->box, colour);
  }
}

void EpisodeRecorder::OnEpisodeStart(const SearchContext& context) {
  geometry_.clear();
  for (int c = 0; c < context.world.num_containers(); ++c) geometry_.push_back(context.world.container(c));
  layout_ = RecorderLayout::Make(options_.video.width, options_.video.height, options_.cameras, geometry_,
                                 canvas_->text_height());
  containers_.assign(geometry_.size(), ContainerView{});
  for (int c = 0; c < static_cast<int>(geometry_.size()); ++c) UpdateMap(context.belief, c);
  const mjrRect& last = layout_.views.back();
  overview_ = OverviewCamera(scene_.model(), scene_.data(), static_cast<double>(last.width) / last.height);
  last_sim_time_ = scene_.data()->time;
  belief_ = &context.belief;
  action_text_ = "looking into every container";
  started_ = true;
  dirty_ = true;
  EmitDue();
}

void EpisodeRecorder::OnDecision(const SearchContext& context, const Decision& decision) {
  if (!started_) return;
  for (int c = 0; c < static_cast<int>(containers_.size()); ++c) {
    ContainerView& view = containers_[static_cast<size_t>(c)];
    view.p = decision.p_target.size() == containers_.size() ? decision.p_target[static_cast<size_t>(c)] : -1.0;
  }
  chosen_ = -1;
  if (decision.status == Decision::Status::kGiveUp) {
    action_text_ = "gives up: " + decision.reason;
  } else if (decision.action.kind == Action::Kind::kLook) {
    chosen_ = decision.action.container;
    action_text_ = fmt::format("look #{} into {}", looks_ + 1, ContainerName(chosen_));
  } else if (const SeenObject* o = context.belief.Find(decision.action.object)) {
    chosen_ = o->container;
    const std::string type = o->type >= 0 && o->type < static_cast<int>(catalog_.size())
                                 ? catalog_.type(static_cast<size_t>(o->type)).name
                                 : "object";
    action_text_ = fmt::format("remove #{} {} from {}", moved_ + 1, type, ContainerName(o->container));
  } else {
    action_text_ = fmt::format("remove object {} (not seen)", decision.action.object);
  }
  if (chosen_ >= 0 && chosen_ < static_cast<int>(containers_.size())) view_container_ = chosen_;
  dirty_ = true;
}

void EpisodeRecorder::OnStep(const Action& action, const StepResult& result) {
  if (!started_) return;
  if (!result.ok) {
    action_text_ += " - refused";
    dirty_ = true;
    return;
  }
  const bool look = action.kind == Action::Kind::kLook;
  const int c = look ? action.container : chosen_;
  const bool known = c >= 0 && c < static_cast<int>(containers_.size());
  if (known) view_container_ = c;
  if (look) {
    action_text_ = fmt::format("look #{} into {}", ++looks_, ContainerName(action.container));
  } else {
    scene_.Replay(action, result, 1.0 / options_.video.fps, [this](double seconds) { Advance(seconds); });
    ++moved_;
  }
  if (known) UpdateMap(*belief_, c);  // the belief has taken the step in: show what it revealed
  Advance(look ? options_.look_hold_s : 0.0);
  KeepForStrip();
}

void EpisodeRecorder::OnPhysicsFrame(const PhysicsFrame& frame) {
  if (!started_) return;
  // MuJoCo resets its time when the physics diverges: a frame never moves the video backwards.
  Advance(std::max(0.0, frame.sim_time - last_sim_time_));
  last_sim_time_ = frame.sim_time;
}

void EpisodeRecorder::OnEpisodeEnd(const EpisodeResult& result) {
  if (!started_) return;
  end_text_ = fmt::format("{}: {} moved", EpisodeStatusName(result.status), moved_);
  chosen_ = -1;
  Advance(options_.end_hold_s);
  KeepForStrip();
  writer_->FinishAs(final_name_ ? final_name_(result) : writer_->path());
}

void EpisodeRecorder::Advance(double seconds) {
  clock_ += seconds;
  dirty_ = true;
  EmitDue();
}

void EpisodeRecorder::EmitDue() {
  const double fps = options_.video.fps;
  while (static_cast<double>(writer_->frames()) <= clock_ * fps + 1e-6) {
    if (dirty_) Render();
    writer_->AddFrame(canvas_->pixels().data(), 3 * canvas_->width(), true);
  }
}

void EpisodeRecorder::Render() {
  dirty_ = false;
  const std::vector<mjrRect>& views = layout_.views;
  const bool head_first = options_.cameras != RecorderCameras::kOverview;
  for (size_t v = 0; v < views.size(); ++v) {
    const bool head = head_first && v == 0;
    canvas_->DrawView(scene_.data(), head ? FixedCamera(scene_.ViewCamera(view_container_)) : overview_, views[v]);
  }
  DrawPanel();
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
}

void EpisodeRecorder::KeepForStrip() {
  if (!options_.keep_strip) return;
  if (dirty_) Render();  // the state as it is now, not the last frame that was due
  const std::vector<uint8_t>& pixels = canvas_->pixels();
  // Half size, top row first: a 2 x 2 box filter.
  const int w = canvas_->width() / 2, h = canvas_->height() / 2, stride = 3 * canvas_->width();
  RgbImage small{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h))};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        const size_t src = static_cast<size_t>((2 * y) * stride + 6 * x + ch);
        const int sum = pixels[src] + pixels[src + 3] + pixels[src + static_cast<size_t>(stride)] +
                        pixels[src + static_cast<size_t>(stride) + 3];
        small.rgb[static_cast<size_t>(3 * ((h - 1 - y) * w + x) + ch)] = static_cast<uint8_t>(sum / 4);
      }
    }
  }
  strip_.push_back(std::move(small));
}

void EpisodeRecorder::DrawPanel() {
  canvas_->Rectangle(layout_.panel, kPanelColour);
  const int label_min_width = 40;
  for (size_t c = 0; c < containers_.size(); ++c) {
    const ContainerView& view = containers_[c];
    const mjrRect& bar = layout_.bars[c];
    const mjrRect& map = layout_.maps[c];
    const mjrRect& column = layout_.columns[c];
    const bool chosen = static_cast<int>(c) == chosen_;
    if (chosen) {  // a frame around the chosen container's column
      const Rgb yellow{1.0f, 0.85f, 0.1f};
      canvas_->Rectangle({column.left, column.bottom, column.width, 2}, yellow);
      canvas_->Rectangle({column.left, column.bottom + column.height - 2, column.width, 2}, yellow);
      canvas_->Rectangle({column.left, column.bottom, 2, column.height}, yellow);
      canvas_->Rectangle({column.left + column.width - 2, column.bottom, 2, column.height}, yellow);
    }
    canvas_->Rectangle(bar, kBarSlotColour);
    if (view.p >= 0.0) {
      const int filled = static_cast<int>(std::lround(std::clamp(view.p, 0.0, 1.0) * bar.height));
      canvas_->Rectangle({bar.left, bar.bottom, bar.width, filled}, chosen ? kChosenBarColour : kBarColour);
    }
    // Top view: runs of cells along x with the same state, one rectangle each.
    canvas_->Rectangle(map, kObservedFreeColour);
    if (view.nx > 0 && view.ny > 0) {
      const auto x_at = [&](int i) { return map.left + static_cast<int>(std::lround(static_cast<double>(i) * map.width / view.nx)); };
      const auto y_at = [&](int j) { return map.bottom + static_cast<int>(std::lround(static_cast<double>(j) * map.height / view.ny)); };
      for (int j = 0; j < view.ny; ++j) {
        for (int i = 0; i < view.nx;) {
          int end = i;
          while (end < view.nx && view.unobserved[static_cast<size_t>(end + view.nx * j)]) ++end;
          if (end > i) {
            canvas_->Rectangle({x_at(i), y_at(j), x_at(end) - x_at(i), y_at(j + 1) - y_at(j)}, kUnobservedColour);
            i = end;
          } else {
            ++i;
          }
        }
      }
    }
    const auto& in = geometry_[c].interior;
    for (const auto& [box, colour] : view.objects) {
      const int x0 = map.left + static_cast<int>(std::lround(box.min[0] / in[0] * map.width));
      const int x1 = map.left + static_cast<int>(std::lround(box.max[0] / in[0] * map.width));
      const int y0 = map.bottom + static_cast<int>(std::lround(box.min[1] / in[1] * map.height));
      const int y1 = map.bottom + static_cast<int>(std::lround(box.max[1] / in[1] * map.height));
      canvas_->Rectangle({x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)}, colour);
    }
    if (column.width >= label_min_width) {
      canvas_->Text(layout_.labels[c], mjGRID_BOTTOMLEFT, view.p >= 0.0 ? fmt::format("{:.2f}", view.p) : "-");
    }
  }
}

RgbImage EpisodeRecorder::Strip(int n) const {
  if (strip_.empty() || n <= 0) return {};
  const int count = std::min<int>(n, static_cast<int>(strip_.size()));
  std::vector<size_t> picks;
  for (int k = 0; k < count; ++k) {
    // Evenly spread over the kept frames, the first and the last included.
    picks.push_back(count == 1 ? strip_.size() - 1
                               : static_cast<size_t>(std::lround(static_cast<double>(k) * (strip_.size() - 1) / (count - 1))));
  }
  return Strip(picks);
}

RgbImage EpisodeRecorder::Strip(const std::vector<size_t>& picks) const {
  std::vector<const RgbImage*> frames;
  for (size_t pick : picks) {
    if (pick < strip_.size()) frames.push_back(&strip_[pick]);
  }
  RgbImage strip;
  if (frames.empty()) return strip;
  const int count = static_cast<int>(frames.size());
  const int w = strip_.front().width, h = strip_.front().height, gap = 4;
  strip.width = count * w + (count - 1) * gap;
  strip.height = h;
  strip.rgb.assign(static_cast<size_t>(3 * strip.width * h), 255);
  for (int k = 0; k < count; ++k) {
    const RgbImage& frame = *frames[static_cast<size_t>(k)];
    for (int y = 0; y < h; ++y) {
      std::copy_n(frame.rgb.data() + static_cast<size_t>(3 * y * w), static_cast<size_t>(3 * w),
                  strip.rgb.data() + static_cast<size_t>(3 * (y * strip.width + k * (w + gap))));
    }
  }
  return strip;
}

}  // namespace rummage
