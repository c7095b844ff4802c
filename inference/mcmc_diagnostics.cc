#include "inference/mcmc_diagnostics.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rummage {

double EffectiveSampleSize(const double* x, size_t n, size_t stride) {
  if (n < 4) return static_cast<double>(n);
  double mean = 0.0;
  for (size_t i = 0; i < n; ++i) mean += x[i * stride];
  mean /= static_cast<double>(n);
  Eigen::VectorXd centred(static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) centred[static_cast<Eigen::Index>(i)] = x[i * stride] - mean;
  // Eigen's dot product runs in SIMD lanes: the lags the estimator needs (a handful for a well-mixing chain) cost a
  // few passes over contiguous memory.
  auto autocovariance = [&](size_t lag) {
    const Eigen::Index m = static_cast<Eigen::Index>(n - lag);
    return centred.head(m).dot(centred.segment(static_cast<Eigen::Index>(lag), m)) / static_cast<double>(n);
  };
  const double variance = autocovariance(0);
  if (!(variance > 1e-300)) return static_cast<double>(n);
  // Sum consecutive pairs Gamma_m = rho(2m) + rho(2m+1) while positive, enforcing monotone decrease.
  double tau = -1.0;  // tau = -1 + 2 * sum_m Gamma_m  (Gamma_0 includes rho(0) = 1)
  double previous_pair = std::numeric_limits<double>::infinity();
  for (size_t lag = 0; lag + 1 < n; lag += 2) {
    double pair = (autocovariance(lag) + autocovariance(lag + 1)) / variance;
    if (pair <= 0.0) break;
    pair = std::min(pair, previous_pair);
    previous_pair = pair;
    tau += 2.0 * pair;
  }
  const double nd = static_cast<double>(n);
  const double ess = nd / std::max(tau, 1.0 / std::log10(nd));
  return std::min(ess, nd * std::log10(nd));
}

}  // namespace rummage
