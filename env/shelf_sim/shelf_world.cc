#include "env/shelf_sim/shelf_world.h"

#include <cmath>

#include "core/front_view.h"

namespace rummage {
namespace {

FrontViewGrid GridOf(const ContainerGeometry& c) {
  const std::array<int, 3> cells = c.Cells();
  return FrontViewGrid{cells[0], c.resolution, c.interior[1]};
}

}  // namespace

ShelfWorld::ShelfWorld(const Domain& domain, const ShelfWorldOptions& options)
    : domain_(domain),
      options_(options),
      removed_(domain.objects.size(), false),
      seen_(domain.objects.size(), false) {
  for (const ContainerGeometry& c : domain_.containers) {
    const FrontViewGrid grid = GridOf(c);
    reported_depth_.emplace_back(static_cast<size_t>(grid.nx), 0.0);
  }
}

double ShelfWorld::ActionCost(const Action& action) const {
  if (action.kind == Action::Kind::kLook) return options_.look_cost;
  if (options_.cost_model == ShelfWorldOptions::CostModel::kUnit) return 1.0;
  if (action.object < 0 || action.object >= static_cast<int>(domain_.objects.size())) return 0.0;
  return 0.5 + 50.0 * domain_.objects[static_cast<size_t>(action.object)].box.Volume();
}

std::vector<int> ShelfWorld::RemovableObjects(int container) const {
  return domain_.RemovableObjects(container, seen_, removed_);
}

StepResult ShelfWorld::Step(const Action& action) {
  StepResult result;
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) {
      return StepResult{false, "look: no such container", {}, 0.0};
    }
    result.observation = View(action.container);
    result.cost = options_.look_cost;
  } else {
    const std::string error = domain_.RemovalError(action.object, seen_, removed_);
    if (!error.empty()) return StepResult{false, "remove: " + error, {}, 0.0};
    result.cost = ActionCost(action);
    removed_[static_cast<size_t>(action.object)] = true;
    // The robot watches the container while it takes the object out: what the removal uncovers is observed.
    result.observation = View(domain_.objects[static_cast<size_t>(action.object)].container);
  }
  result.done = ReportsType(result.observation, domain_.target_type);
  result.info["new_objects"] = result.observation.objects.size();
  return result;
}

Observation ShelfWorld::View(int c) {
  const ContainerGeometry& geometry = domain_.containers[static_cast<size_t>(c)];
  const FrontViewGrid grid = GridOf(geometry);
  const std::vector<int> ids = domain_.ObjectsIn(c);
  std::vector<Box3> boxes;
  std::vector<bool> ignore;
  for (int id : ids) {
    boxes.push_back(domain_.objects[static_cast<size_t>(id)].box);
    ignore.push_back(removed_[static_cast<size_t>(id)]);
  }
  const std::vector<RayHit> hits = CastFrontRays(grid, boxes, ignore);
  Observation observation;
  for (const RayHit& hit : hits) {
    if (hit.box < 0) continue;
    const int id = ids[static_cast<size_t>(hit.box)];
    if (!seen_[static_cast<size_t>(id)]) {
      seen_[static_cast<size_t>(id)] = true;
      const DomainObject& o = domain_.objects[static_cast<size_t>(id)];
      observation.objects.push_back({id, o.type, c, o.box});
    }
  }
  // New free space per line of sight: the column's full-height slab, merged over neighbouring columns alike. A
  // column is free only up to the nearest object overlapping any part of its width (the line of sight at its
  // centre may slip past the edge of an object that still takes part of the column).
  std::vector<double>& reported = reported_depth_[static_cast<size_t>(c)];
  const double r = grid.resolution, height = geometry.interior[2];
  std::vector<double> clear(static_cast<size_t>(grid.nx));
  for (int i = 0; i < grid.nx; ++i) {
    double depth = hits[static_cast<size_t>(i)].y;
    for (size_t b = 0; b < boxes.size(); ++b) {
      if (!ignore[b] && boxes[b].min[0] < (i + 1) * r && boxes[b].max[0] > i * r) depth = std::min(depth, boxes[b].min[1]);
    }
    clear[static_cast<size_t>(i)] = std::max(depth, reported[static_cast<size_t>(i)]);
  }
  int i = 0;
  while (i < grid.nx) {
    const double from = reported[static_cast<size_t>(i)], to = clear[static_cast<size_t>(i)];
    if (to <= from + 1e-12) {
      ++i;
      continue;
    }
    int end = i + 1;
    while (end < grid.nx && reported[static_cast<size_t>(end)] == from && clear[static_cast<size_t>(end)] == to) ++end;
    observation.free_space.push_back({c, Box3{{i * r, from, 0.0}, {end * r, to, height}}});
    for (int k = i; k < end; ++k) reported[static_cast<size_t>(k)] = to;
    i = end;
  }
  return observation;
}

}  // namespace rummage
