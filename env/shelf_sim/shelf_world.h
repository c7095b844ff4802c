// The geometric shelf world of the paper's Section IV: no physics, exact geometry, the occlusion model of
// core/front_view.h. Objects are taken out through the opening, so only a seen object with nothing in front of it
// (no other object overlapping its x range closer to the opening) can be removed.
#pragma once

#include <vector>

#include "env/domain.h"
#include "env/world.h"

namespace rummage {

struct ShelfWorldOptions {
  // Cost of a removal: "unit" = 1 per item moved (the paper's measure); "volume" = 0.5 + 50 * volume in m^3
  // (a pot costs about twice a cup), for cost-aware policies.
  enum class CostModel { kUnit, kVolume };
  CostModel cost_model = CostModel::kUnit;
  double look_cost = 0.0;  // looks are free in the paper's experiment (manipulation dominates)
};

class ShelfWorld final : public World {
 public:
  ShelfWorld(const Domain& domain, const ShelfWorldOptions& options);

  int num_containers() const override { return static_cast<int>(domain_.containers.size()); }
  const ContainerGeometry& container(int c) const override { return domain_.containers[static_cast<size_t>(c)]; }
  StepResult Step(const Action& action) override;
  double ActionCost(const Action& action) const override;
  std::vector<int> RemovableObjects(int container) const override;

  bool IsRemoved(int object) const { return removed_[static_cast<size_t>(object)]; }
  bool IsSeen(int object) const { return seen_[static_cast<size_t>(object)]; }
  const Domain& domain() const { return domain_; }

 private:
  Observation View(int container);

  const Domain& domain_;
  ShelfWorldOptions options_;
  std::vector<bool> removed_, seen_;
  std::vector<std::vector<double>> reported_depth_;  // per container, per line of sight: free space reported so far
};

}  // namespace rummage
