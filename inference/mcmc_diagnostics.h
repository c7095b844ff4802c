// Effective sample size of a Markov chain (Geyer's initial monotone sequence estimator).
#pragma once

#include <cstddef>

namespace rummage {

// ESS of the scalar chain x[0], x[stride], ..., x[(n-1)*stride]. Returns n for a constant chain
// (nothing to learn) and never more than n * log10(n) (antithetic chains are capped, as Stan does).
double EffectiveSampleSize(const double* x, size_t n, size_t stride = 1);

}  // namespace rummage
