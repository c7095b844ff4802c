// Policies that score every removable object by what its removal is predicted to reveal, per unit of its real
// cost (the world reports costs; with unit costs they rank by the prediction alone):
//  - expected cost per item (after Dogar et al., "Object search by manipulation"): P(target revealed) / cost;
//  - information gain: expected reduction of the entropy of the target's location / cost, the location being
//    whether a target hides in each container (independent, as in the model), so a removal in c changes c's term.
// Predictions come from Algorithm 1's packed configurations. When no removal is predicted to reveal anything
// (the target would be two layers deep), both fall back to P(target in c) / cost of the container's front object,
// so they dig where the target most likely is instead of stalling.
#include <cmath>

#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"
#include "planners/policies/sampling_policy.h"

namespace rummage {
namespace {

class RemovalScoringPolicy final : public SamplingPolicy {
 public:
  RemovalScoringPolicy(const PolicyParams& params, bool information_gain)
      : SamplingPolicy(params), information_gain_(information_gain) {}

  Decision Choose(SearchContext& context) override {
    std::vector<double> presence = TargetProbability(context, true);
    std::vector<int> objects;
    std::vector<double> scores, fallback;
    for (int c = 0; c < context.world.num_containers(); ++c) {
      for (int id : context.RemovableObjects(c)) {
        const double cost = std::max(context.world.ActionCost(Action::Remove(id)), 1e-9);
        double value = 0.0;
        if (presence[static_cast<size_t>(c)] > 0.0) {
          const RevealPrediction prediction = PredictReveal(context, id);
          if (information_gain_) {
            // Revealed: presence known (entropy 0). Not revealed: presence drops to p_hidden_after / (1 - p).
            const double p = prediction.p_reveal;
            const double after = p < 1.0 ? prediction.p_hidden_after / (1.0 - p) : 0.0;
            value = PresenceEntropy(presence[static_cast<size_t>(c)]) - (1.0 - p) * PresenceEntropy(after);
          } else {
            value = prediction.p_reveal;
          }
        }
        objects.push_back(id);
        scores.push_back(value / cost);
        fallback.push_back(presence[static_cast<size_t>(c)] / cost);
      }
    }
    if (objects.empty()) return Decision::GiveUp("no object can be taken out", std::move(presence));
    int chosen = ArgmaxWithRandomTies(scores, context.rng);
    if (scores[static_cast<size_t>(chosen)] <= 1e-12) {
      // Rank containers by presence, then take that container's largest front object.
      chosen = ArgmaxWithRandomTies(fallback, context.rng);
      const SeenObject* seen = context.belief.Find(objects[static_cast<size_t>(chosen)]);
      const int front = seen ? LargestFrontObject(context, seen->container) : -1;
      if (front >= 0) return Decision::Act(Action::Remove(front), std::move(presence));
    }
    return Decision::Act(Action::Remove(objects[static_cast<size_t>(chosen)]), std::move(presence));
  }

 private:
  bool information_gain_;
};

}  // namespace

PolicyInfo ExpectedCostPolicyInfo() {
  return {"expected-cost",
          "Expected cost per item (after Dogar et al.): P(target revealed by the removal) / removal cost",
          {SamplingPolicy::SamplesParam()},
          [](const PolicyParams& p) { return std::make_unique<RemovalScoringPolicy>(p, false); }};
}

PolicyInfo InformationGainPolicyInfo() {
  return {"info-gain", "Expected reduction of the entropy of the target's location per unit removal cost",
          {SamplingPolicy::SamplesParam()},
          [](const PolicyParams& p) { return std::make_unique<RemovalScoringPolicy>(p, true); }};
}

}  // namespace rummage
