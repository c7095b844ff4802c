// Algorithm 1 of the paper: P(q in c | observed types) for every type q in one pass.
//
// For each posterior theta sample, types are drawn from theta one at a time and packed into the container's
// remaining unobserved space; the configuration ends at the first type that does not fit (that type is not
// skipped: skipping would bias configurations towards small objects). P(q in c) is the fraction of configurations
// that contain q.
#pragma once

#include <vector>

#include "core/random.h"
#include "inference/packing.h"
#include "inference/posterior_sampler.h"

namespace rummage {

struct ContentsEstimate {
  std::vector<double> p_in;        // per type: P(at least one object of the type in the unobserved space)
  std::vector<double> theta_mean;  // per type: posterior mean composition, the "Sim" score
  double expected_hidden = 0.0;    // expected number of objects still hidden in the unobserved space
  int num_samples = 0;
  // The packed configurations themselves (objects with positions), one per theta sample, when asked for:
  // samples of the hidden contents that policies can use as particles.
  std::vector<std::vector<Placement>> configurations;
};

// space's templates must be indexed like the samples' types. Deterministic given rng's state.
ContentsEstimate EstimateContents(const PosteriorSamples& samples, const PackingSpace& space, Rng& rng,
                                  bool keep_configurations = false);

}  // namespace rummage
