// Base for policies that use the posterior: a "samples" parameter sets how many posterior samples (and packed
// configurations) each container estimate uses.
#pragma once

#include "planners/policy.h"
#include "planners/policy_registry.h"

namespace rummage {

class SamplingPolicy : public Policy {
 public:
  explicit SamplingPolicy(const PolicyParams& params) : samples_(params.Int("samples")) {}
  PosteriorOptions posterior_options() const override {
    PosteriorOptions options = Policy::posterior_options();
    options.num_samples = samples_;
    return options;
  }
  static ParamSpec SamplesParam() {
    return {"samples", ParamSpec::Type::kInt, 300, 10, 100000,
            "posterior samples (= packed configurations) per container estimate"};
  }

 private:
  int samples_;
};

}  // namespace rummage
