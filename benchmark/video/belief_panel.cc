#include "benchmark/video/belief_panel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rummage {

bool ParseRecorderCameras(const std::string& name, RecorderCameras* cameras) {
  return ParseIn(kRecorderCameraNames, name, cameras);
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

void BeliefPanel::Start(const std::vector<ContainerGeometry>& containers, const RecorderLayout& layout,
                        SearchBelief& belief) {
  geometry_ = containers;
  layout_ = layout;
  views_.assign(geometry_.size(), ContainerView{});
  chosen_ = -1;
  for (int c = 0; c < static_cast<int>(geometry_.size()); ++c) UpdateMap(belief, c);
}

void BeliefPanel::SetPredictions(const std::vector<double>& p_target) {
  for (size_t c = 0; c < views_.size(); ++c) views_[c].p = p_target.size() == views_.size() ? p_target[c] : -1.0;
}

std::string BeliefPanel::ContainerName(int c) const {
  const bool known = c >= 0 && c < static_cast<int>(geometry_.size());
  return known && !geometry_[static_cast<size_t>(c)].name.empty() ? geometry_[static_cast<size_t>(c)].name
                                                                   : "container " + std::to_string(c);
}

void BeliefPanel::UpdateMap(SearchBelief& belief, int c) {
  ContainerView& view = views_[static_cast<size_t>(c)];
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

void BeliefPanel::Draw(FrameCanvas& canvas) const {
  canvas.Rectangle(layout_.panel, kPanelColour);
  const int label_min_width = 40;
  for (size_t c = 0; c < views_.size(); ++c) {
    const ContainerView& view = views_[c];
    const mjrRect& bar = layout_.bars[c];
    const mjrRect& map = layout_.maps[c];
    const mjrRect& column = layout_.columns[c];
    const bool chosen = static_cast<int>(c) == chosen_;
    if (chosen) {  // a frame around the chosen container's column
      const Rgb yellow{1.0f, 0.85f, 0.1f};
      canvas.Rectangle({column.left, column.bottom, column.width, 2}, yellow);
      canvas.Rectangle({column.left, column.bottom + column.height - 2, column.width, 2}, yellow);
      canvas.Rectangle({column.left, column.bottom, 2, column.height}, yellow);
      canvas.Rectangle({column.left + column.width - 2, column.bottom, 2, column.height}, yellow);
    }
    canvas.Rectangle(bar, kBarSlotColour);
    if (view.p >= 0.0) {
      const int filled = static_cast<int>(std::lround(std::clamp(view.p, 0.0, 1.0) * bar.height));
      canvas.Rectangle({bar.left, bar.bottom, bar.width, filled}, chosen ? kChosenBarColour : kBarColour);
    }
    // Top view: runs of cells along x with the same state, one rectangle each.
    canvas.Rectangle(map, kObservedFreeColour);
    if (view.nx > 0 && view.ny > 0) {
      const auto x_at = [&](int i) { return map.left + static_cast<int>(std::lround(static_cast<double>(i) * map.width / view.nx)); };
      const auto y_at = [&](int j) { return map.bottom + static_cast<int>(std::lround(static_cast<double>(j) * map.height / view.ny)); };
      for (int j = 0; j < view.ny; ++j) {
        for (int i = 0; i < view.nx;) {
          int end = i;
          while (end < view.nx && view.unobserved[static_cast<size_t>(end + view.nx * j)]) ++end;
          if (end > i) {
            canvas.Rectangle({x_at(i), y_at(j), x_at(end) - x_at(i), y_at(j + 1) - y_at(j)}, kUnobservedColour);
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
      canvas.Rectangle({x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)}, colour);
    }
    if (column.width >= label_min_width) {
      canvas.Text(layout_.labels[c], mjGRID_BOTTOMLEFT, view.p >= 0.0 ? fmt::format("{:.2f}", view.p) : "-");
    }
  }
}

}  // namespace rummage
