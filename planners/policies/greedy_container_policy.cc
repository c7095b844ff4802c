// Sim and Sim+Geom (paper Sec. IV): search the container most likely to hold the target, taking out its largest
// front object. Sim scores containers by the posterior theta of the target (type similarity only) and considers
// only non-empty containers (some space still unobserved); Sim+Geom scores them by Algorithm 1's P(target in c),
// which already knows whether the unobserved space could hold the target.
#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"
#include "planners/policies/sampling_policy.h"

namespace rummage {
namespace {

class GreedyContainerPolicy final : public SamplingPolicy {
 public:
  GreedyContainerPolicy(const PolicyParams& params, bool geometric) : SamplingPolicy(params), geometric_(geometric) {}

  Decision Choose(SearchContext& context) override {
    // Sim takes the posterior theta of the target as its P(target in c) (paper Sec. IV), so that is what its
    // decisions report.
    std::vector<double> all = geometric_ ? TargetProbability(context) : TargetTheta(context);
    std::vector<int> candidates = geometric_ ? ContainersWithRemovableObjects(context) : NonEmptyContainers(context);
    if (candidates.empty()) candidates = ContainersWithRemovableObjects(context);
    if (candidates.empty()) return Decision::GiveUp("no container has an object that can be taken out", std::move(all));
    std::vector<double> scores;
    for (int c : candidates) scores.push_back(all[static_cast<size_t>(c)]);
    int chosen = ArgmaxWithRandomTies(scores, context.rng);
    if (geometric_ && scores[static_cast<size_t>(chosen)] <= 0.0) {
      // No unobserved space can hold the target under the model (it is then wrong about this domain): fall back
      // to type similarity rather than stall.
      const std::vector<double> theta = TargetTheta(context);
      for (size_t i = 0; i < candidates.size(); ++i) scores[i] = theta[static_cast<size_t>(candidates[i])];
      chosen = ArgmaxWithRandomTies(scores, context.rng);
    }
    const Action action = Action::Remove(LargestFrontObject(context, candidates[static_cast<size_t>(chosen)]));
    return Decision::Act(action, std::move(all));
  }

 private:
  bool geometric_;
};

}  // namespace

PolicyInfo SimPolicyInfo() {
  return {"sim", "Greedy on the posterior theta of the target: type co-occurrence only (paper Sec. IV)",
          {SamplingPolicy::SamplesParam()},
          [](const PolicyParams& p) { return std::make_unique<GreedyContainerPolicy>(p, false); }};
}

PolicyInfo SimGeomPolicyInfo() {
  return {"sim-geom", "Greedy on P(target in c) from Algorithm 1: co-occurrence and spatial constraints (paper Sec. IV)",
          {SamplingPolicy::SamplesParam()},
          [](const PolicyParams& p) { return std::make_unique<GreedyContainerPolicy>(p, true); }};
}

}  // namespace rummage
