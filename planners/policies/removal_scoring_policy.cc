// Policies that score every removable object by what its removal is predicted to reveal, per unit of its real
// cost (the world reports costs; with unit costs they rank by the prediction alone):
//  - expected cost per item (after Dogar et al., "Object search by manipulation"): P(target revealed) / cost;
//  - information gain: expected reduction of the entropy of the target's location / cost, the location being
//    whether a target hides in each container (independent, as in the model), so a removal in c changes c's term.
// Predictions come from Algorithm 1's packed configurations. When no removal is predicted to reveal anything
// (the target would be two layers deep), both fall back to P(target in c) / cost of the container's front object,
// so they dig where the target most likely is instead of stalling.
#include <algorithm>
#include <cmath>

#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"
#include "planners/policies/sampling_policy.h"

namespace rummage {
namespace {

class RemovalScoringPolicy final : public SamplingPolicy {
 public:
  RemovalScoringPolicy(const PolicyParams& params, bool information_gain, bool given_some_target = false)
      : SamplingPolicy(params), information_gain_(information_gain), given_some_target_(given_some_target) {}

  Decision Choose(SearchContext& context) override {
    std::vector<double> presence = TargetProbability(context, true);
    // given_some_target: the task's statement (some container hides a target) scales every presence by the same
    // 1 / (1 - prod (1 - p)); expected cost ranks by a ratio, so only information gain's entropies change.
    const double some = given_some_target_ ? ProbabilityOfSomeTarget(presence) : 1.0;
    const double scale = some > 0.0 ? 1.0 / some : 1.0;
    // Costs are asked for only where they can decide something: an object whose removal is predicted to reveal
    // something, or, for the fallback, one in a container that may hide the target. Everything else scores 0 at any
    // cost. A cost can be an arm plan (pr2-arm: seconds), and each plan is seeded by its object and scene alone, so
    // asking for fewer changes no decision and no plan.
    std::vector<int> objects, containers;
    std::vector<double> values, costs;
    for (int c = 0; c < context.world.num_containers(); ++c) {
      for (int id : context.RemovableObjects(c)) {
        double value = 0.0;
        if (presence[static_cast<size_t>(c)] > 0.0) {
          const RevealPrediction prediction = PredictReveal(context, id);
          if (information_gain_) {
            // Revealed: presence known (entropy 0). Not revealed: presence drops to p_hidden_after / (1 - p).
            const double p = std::min(1.0, scale * prediction.p_reveal);
            const double after = p < 1.0 ? std::min(1.0, scale * prediction.p_hidden_after / (1.0 - p)) : 0.0;
            value = PresenceEntropy(std::min(1.0, scale * presence[static_cast<size_t>(c)])) - (1.0 - p) * PresenceEntropy(after);
          } else {
            value = prediction.p_reveal;
          }
        }
        objects.push_back(id);
        containers.push_back(c);
        values.push_back(value);
      }
    }
    if (objects.empty()) return Decision::GiveUp("no object can be taken out", std::move(presence));
    costs.assign(objects.size(), -1.0);  // -1: not asked yet
    const auto cost_of = [&](size_t i) {
      if (costs[i] < 0.0) costs[i] = std::max(context.world.ActionCost(Action::Remove(objects[i])), 1e-9);
      return costs[i];
    };
    std::vector<double> scores(objects.size(), 0.0);
    for (size_t i = 0; i < objects.size(); ++i) {
      if (values[i] != 0.0) scores[i] = values[i] / cost_of(i);
    }
    int chosen = ArgmaxWithRandomTies(scores, context.rng);
    if (scores[static_cast<size_t>(chosen)] <= 1e-12) {
      // Rank containers by presence, then take that container's largest front object.
      std::vector<double> fallback(objects.size(), 0.0);
      for (size_t i = 0; i < objects.size(); ++i) {
        const double p = presence[static_cast<size_t>(containers[i])];
        if (p > 0.0) fallback[i] = p / cost_of(i);
      }
      chosen = ArgmaxWithRandomTies(fallback, context.rng);
      const SeenObject* seen = context.belief.Find(objects[static_cast<size_t>(chosen)]);
      const int front = seen ? LargestFrontObject(context, seen->container) : -1;
      if (front >= 0) return Decision::Act(Action::Remove(front), std::move(presence));
    }
    return Decision::Act(Action::Remove(objects[static_cast<size_t>(chosen)]), std::move(presence));
  }

 private:
  bool information_gain_, given_some_target_;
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
          {SamplingPolicy::SamplesParam(),
           {"given_some_target", ParamSpec::Type::kBool, 0, 0, 1,
            "take the entropies of P(target in c | some container hides one), the task's statement, instead of the "
            "model's P(target in c) (on paper-fig4 it moves 1.3x (cup) and 1.6x (pot) more items)"}},
          [](const PolicyParams& p) {
            return std::make_unique<RemovalScoringPolicy>(p, true, p.Bool("given_some_target"));
          }};
}

}  // namespace rummage
