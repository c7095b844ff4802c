// Systematic (paper Sec. IV): containers in a random order, each emptied until the target is found.
#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"

namespace rummage {
namespace {

class SystematicPolicy final : public Policy {
 public:
  void Reset(SearchContext& context) override {
    order_.clear();
    for (int c = 0; c < context.world.num_containers(); ++c) order_.push_back(c);
    for (size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[context.rng.Below(i)]);
  }
  Decision Choose(SearchContext& context) override {
    for (int c : order_) {
      const int object = LargestFrontObject(context, c);
      if (object >= 0) return Decision::Act(Action::Remove(object));
    }
    return Decision::GiveUp("nothing left to move anywhere");
  }
  PosteriorOptions posterior_options() const override {
    PosteriorOptions options = Policy::posterior_options();
    options.num_samples = 10;  // unused: the belief is never queried
    return options;
  }

 private:
  std::vector<int> order_;
};

}  // namespace

PolicyInfo SystematicPolicyInfo() {
  return {"systematic", "Containers in random order, each emptied until the target is found (paper Sec. IV)", {},
          [](const PolicyParams&) { return std::make_unique<SystematicPolicy>(); }};
}

}  // namespace rummage
