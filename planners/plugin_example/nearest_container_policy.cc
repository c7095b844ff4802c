// Example plugin: "nearest-first" searches containers in index order (as if they stood in a row and the robot
// walked along it), taking out the first of its removable objects (the lowest id, SearchContext::RemovableObjects),
// but skips a container once Algorithm 1 gives the target a probability below `min_probability` there.
#include "planners/plugin.h"  // from <prefix>/include/rummage, set by rummage::planners
#include "planners/policy.h"

#include <memory>

namespace {

class NearestFirstPolicy final : public rummage::Policy {
 public:
  explicit NearestFirstPolicy(double min_probability) : min_probability_(min_probability) {}

  rummage::Decision Choose(rummage::SearchContext& context) override {
    // Algorithm 1's P(target in c) per container; returned with the decision, so the runner records it too.
    std::vector<double> p;
    for (int c = 0; c < context.belief.num_containers(); ++c) {
      p.push_back(context.belief.container(c).Estimate(context.rng).p_in[static_cast<size_t>(context.target_type)]);
    }
    int fallback = -1;
    for (int c = 0; c < context.world.num_containers(); ++c) {
      const std::vector<int> removable = context.RemovableObjects(c);
      if (removable.empty()) continue;
      if (fallback < 0) fallback = removable.front();
      if (p[static_cast<size_t>(c)] >= min_probability_) {
        return rummage::Decision::Act(rummage::Action::Remove(removable.front()), std::move(p));
      }
    }
    if (fallback < 0) return rummage::Decision::GiveUp("nothing left to take out", std::move(p));
    return rummage::Decision::Act(rummage::Action::Remove(fallback), std::move(p));
  }

 private:
  double min_probability_;
};

void RegisterPolicies(rummage::PolicyRegistry* registry) {
  registry->Register({"nearest-first",
                      "Example plugin: containers in index order, skipping those where P(target in c) is low",
                      {{"min_probability", rummage::ParamSpec::Type::kDouble, 0.05, 0.0, 1.0,
                        "skip containers whose P(target in c) is below this"}},
                      [](const rummage::PolicyParams& params) {
                        return std::make_unique<NearestFirstPolicy>(params.Double("min_probability"));
                      }});
}

#ifndef EXAMPLE_PLUGIN_ABI
#define EXAMPLE_PLUGIN_ABI RUMMAGE_PLUGIN_ABI_VERSION
#endif

const rummage::PluginInfo kInfo{EXAMPLE_PLUGIN_ABI, "rummage-example", RegisterPolicies};

}  // namespace

extern "C" const rummage::PluginInfo* rummage_plugin_info() { return &kInfo; }
