#include "env/shelf_sim/shelf_world.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/front_view.h"

namespace rummage {
namespace {

FrontViewGrid GridOf(const ContainerGeometry& c) {
  const std::array<int, 3> cells = c.Cells();
  return FrontViewGrid{cells[0], c.resolution, c.interior[1]};
}

}  // namespace

const OptionList<ShelfWorldOptions>& ShelfWorldOptions::Fields() {
  static const OptionList<ShelfWorldOptions> list =
      OptionList<ShelfWorldOptions>()
          .Number("look_cost", [](auto& o) -> auto& { return o.look_cost; }, Bounds::Closed(0, 1000), "",
                  "what one look costs, in the cost model's units (the paper's looks are free)")
          .Number("miss_rate", [](auto& o) -> auto& { return o.miss_rate; }, Bounds::ClosedOpen(0, 1), "",
                  "noisy detector: the chance that a look leaves an object in view unreported")
          .Number("confusion_rate", [](auto& o) -> auto& { return o.confusion_rate; }, Bounds::Closed(0, 1), "",
                  "noisy detector: the chance that an object's first detection reports another type");
  return list;
}

ShelfWorld::ShelfWorld(const Domain& domain, const ShelfWorldOptions& options, int num_types)
    : DomainWorld(domain), options_(options), detector_(options.miss_rate, options.confusion_rate, num_types) {
  ShelfWorldOptions::Fields().Check(options_, "shelf world options", "");
  Reset(0);
}

void ShelfWorld::Reset(uint64_t seed) {
  ForgetSeenAndRemoved();
  detector_.Reset(seed, domain_.objects.size());
  reported_depth_.clear();
  for (const ContainerGeometry& c : domain_.containers) {
    reported_depth_.emplace_back(static_cast<size_t>(GridOf(c).nx), 0.0);
  }
}

double ShelfWorld::ActionCost(const Action& action) const {
  if (action.kind == Action::Kind::kLook) {
    return action.container >= 0 && action.container < num_containers() ? options_.look_cost : kUnaskable;
  }
  if (!SearcherMayAskToRemove(action.object)) return kUnaskable;
  return RemovalCost(options_.cost_model, domain_.objects[static_cast<size_t>(action.object)].box);
}

ShelfWorld::Rays ShelfWorld::CastRays(int c) const {
  Rays rays;
  rays.ids = domain_.ObjectsIn(c);
  for (int id : rays.ids) {
    rays.boxes.push_back(domain_.objects[static_cast<size_t>(id)].box);
    rays.ignore.push_back(removed_[static_cast<size_t>(id)]);
  }
  rays.hits = CastFrontRays(GridOf(domain_.containers[static_cast<size_t>(c)]), rays.boxes, rays.ignore);
  return rays;
}

std::vector<int> ShelfWorld::ObjectsInView(int c) {
  const Rays rays = CastRays(c);
  std::vector<bool> hit(rays.ids.size(), false);
  for (const RayHit& h : rays.hits) {
    if (h.box >= 0) hit[static_cast<size_t>(h.box)] = true;
  }
  std::vector<int> visible;
  for (size_t i = 0; i < rays.ids.size(); ++i) {
    if (hit[i]) visible.push_back(rays.ids[i]);
  }
  return visible;
}

StepResult ShelfWorld::Step(const Action& action) {
  StepResult result;
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) {
      return StepResult::Refused(Refusal::kNoSuchContainer, "look: no such container");
    }
    result.observation = View(action.container);
    result.cost = options_.look_cost;
  } else {
    std::string why;
    const Refusal refusal = domain_.RemovalRefusal(action.object, seen_, removed_, &why);
    if (refusal != Refusal::kNone) return StepResult::Refused(refusal, "remove: " + why);
    result.cost = ActionCost(action);
    removed_[static_cast<size_t>(action.object)] = true;
    // The robot watches the container while it takes the object out: what the removal uncovers is observed.
    result.observation = View(domain_.objects[static_cast<size_t>(action.object)].container);
  }
  int visible = 0;
  for (int id : domain_.ObjectsIn(action.kind == Action::Kind::kLook
                                      ? action.container
                                      : domain_.objects[static_cast<size_t>(action.object)].container)) {
    visible += seen_[static_cast<size_t>(id)] && !removed_[static_cast<size_t>(id)] ? 1 : 0;
  }
  result.info.visible_objects = visible + missed_;  // every seen object stays in view until removed
  result.info.missed_detections = missed_;
  return result;
}

Observation ShelfWorld::View(int c) {
  const ContainerGeometry& geometry = domain_.containers[static_cast<size_t>(c)];
  const FrontViewGrid grid = GridOf(geometry);
  const Rays rays = CastRays(c);
  const std::vector<int>& ids = rays.ids;
  const std::vector<Box3>& boxes = rays.boxes;
  const std::vector<bool>& ignore = rays.ignore;
  const std::vector<RayHit>& hits = rays.hits;
  Observation observation;
  // The objects in view not yet seen, once each, in the order the lines of sight meet them from the left (the
  // detector's draws come in that order).
  std::vector<int> in_view;
  for (const RayHit& hit : hits) {
    const int id = hit.box >= 0 ? ids[static_cast<size_t>(hit.box)] : -1;
    if (id >= 0 && !seen_[static_cast<size_t>(id)] && std::find(in_view.begin(), in_view.end(), id) == in_view.end()) {
      in_view.push_back(id);
    }
  }
  missed_ = 0;
  for (int id : in_view) {
    if (detector_.Misses()) {
      ++missed_;
      continue;
    }
    seen_[static_cast<size_t>(id)] = true;
    const DomainObject& o = domain_.objects[static_cast<size_t>(id)];
    observation.objects.push_back({id, detector_.ReportedType(id, o.type), c, o.box});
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

namespace {

class ShelfWorldFactory final : public WorldFactory {
 public:
  ShelfWorldFactory(const ShelfWorldOptions& options, int num_types) : options_(options), num_types_(num_types) {}
  const std::string& name() const override { return name_; }
  std::unique_ptr<World> Create(const Domain& domain) const override {
    return std::make_unique<ShelfWorld>(domain, options_, num_types_);
  }
  nlohmann::json Describe() const override {
    nlohmann::json described = {
        {"name", name_}, {"cost_model", CostModelName(options_.cost_model)}, {"look_cost", options_.look_cost}};
    if (options_.miss_rate > 0 || options_.confusion_rate > 0) {
      described["miss_rate"] = options_.miss_rate;
      described["confusion_rate"] = options_.confusion_rate;
    }
    return described;
  }

 private:
  std::string name_ = "shelf";
  ShelfWorldOptions options_;
  int num_types_;
};

}  // namespace

void RegisterShelfWorld(WorldRegistry& registry) {
  registry.Register({"shelf", "The geometric shelf world of the paper's Section IV: exact geometry, front-view occlusion",
                     [](const WorldConfig& config) -> std::unique_ptr<WorldFactory> {
                       ShelfWorldOptions options;
                       options.cost_model = config.cost_model;
                       if (config.options != nullptr) {
                         ShelfWorldOptions::Fields().Read(JsonField(*config.options, config.suite_path, "shelf"),
                                                          &options);
                       }
                       const int types = config.catalog != nullptr ? static_cast<int>(config.catalog->size()) : 0;
                       return std::make_unique<ShelfWorldFactory>(options, types);
                     }});
}

}  // namespace rummage
