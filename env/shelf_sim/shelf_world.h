// The geometric shelf world of the paper's Section IV: no physics, exact geometry, the occlusion model of
// core/front_view.h. Objects are taken out through the opening, so only a seen object with nothing in front of it
// (no other object overlapping its x range closer to the opening) can be removed. With miss_rate or confusion_rate
// set, looks go through the noisy detector (env/noisy_detector.h): a missed object stays unseen (the free space in
// front of it is still reported), a confused one is reported with another type; Reset seeds the detector.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/front_view.h"
#include "core/options.h"
#include "env/cost_model.h"
#include "env/domain.h"
#include "env/domain_world.h"
#include "env/noisy_detector.h"
#include "env/world.h"
#include "env/world_registry.h"

namespace rummage {

struct ShelfWorldOptions {
  CostModel cost_model = CostModel::kUnit;  // what a removal costs (env/cost_model.h)
  double look_cost = 0.0;  // per look, in [0, 1000]; looks are free in the paper's experiment (manipulation dominates)
  double miss_rate = 0.0;       // noisy detector (env/noisy_detector.h); 0 and 0 = perfect recognition
  double confusion_rate = 0.0;
  // The suite's "shelf" block, each key named once (cost_model comes from the suite's top level).
  static const OptionList<ShelfWorldOptions>& Fields();
  std::optional<OptionProblem> Problem() const { return Fields().Problem(*this); }
};

class ShelfWorld final : public DomainWorld {
 public:
  // Throws InputError on invalid options. num_types: the catalog's size, what a confusion draws from (below 2:
  // nothing to confuse an object with).
  ShelfWorld(const Domain& domain, const ShelfWorldOptions& options, int num_types = 0);

  // Every seed gives the domain as generated, nothing seen yet; the seed seeds the noisy detector.
  void Reset(uint64_t seed) override;

  StepResult Step(const Action& action) override;
  double ActionCost(const Action& action) const override;
  std::vector<int> ObjectsInView(int container) override;

 private:
  Observation View(int container);
  // The lines of sight into container c through the objects not yet removed.
  struct Rays {
    std::vector<int> ids;      // the container's objects
    std::vector<Box3> boxes;   // theirs, in the same order
    std::vector<bool> ignore;  // removed
    std::vector<RayHit> hits;  // per line of sight, an index into boxes
  };
  Rays CastRays(int container) const;

  ShelfWorldOptions options_;
  NoisyDetector detector_;
  int missed_ = 0;  // objects the last view's detector missed
  std::vector<std::vector<double>> reported_depth_;  // per container, per line of sight: free space reported so far
};

// "shelf": suites may give a "shelf" block with "look_cost"; "cost_model" is honoured.
void RegisterShelfWorld(WorldRegistry& registry);

}  // namespace rummage
