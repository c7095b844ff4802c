// Prior files (inference/composition_prior.h), and a posterior from an accepted prior.
#include <Eigen/Core>

#include "core/json_io.h"
#include "core/random.h"
#include "inference/composition_prior.h"
#include "inference/posterior_sampler.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const rummage::CompositionPrior prior = rummage::CompositionPrior::FromJson(
        rummage::ParseJsonText(rummage::fuzz::Text(data, size), "prior.json"), "prior.json");
    if (prior.num_types() <= 12) {  // an accepted prior must give a usable posterior
      rummage::PosteriorOptions options;
      options.num_samples = 20;
      options.burn_in = 5;
      rummage::PosteriorSampler sampler(prior, options);
      rummage::Rng rng(1);
      Eigen::VectorXd counts = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(prior.num_types()));
      counts[0] = 3;
      const auto samples = sampler.Sample(counts, rng);
      if (!samples.Mean().allFinite()) __builtin_trap();
    }
  } catch (const rummage::InputError&) {
  }
  return 0;
}
