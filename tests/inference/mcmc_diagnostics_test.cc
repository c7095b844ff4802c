#include "inference/mcmc_diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.h"

namespace rummage {
namespace {

TEST(EffectiveSampleSizeTest, IndependentDrawsGiveAboutN) {
  Rng rng(5);
  std::vector<double> x(20000);
  for (double& v : x) v = rng.Normal();
  const double ess = EffectiveSampleSize(x.data(), x.size());
  EXPECT_NEAR(ess / 20000.0, 1.0, 0.1);
}

TEST(EffectiveSampleSizeTest, Ar1ChainMatchesTheory) {
  // AR(1) with coefficient rho has integrated autocorrelation time (1 + rho) / (1 - rho).
  Rng rng(6);
  const double rho = 0.8;
  std::vector<double> x(200000);
  double state = 0.0;
  for (double& v : x) v = state = rho * state + std::sqrt(1 - rho * rho) * rng.Normal();
  const double expected = 200000.0 * (1 - rho) / (1 + rho);
  EXPECT_NEAR(EffectiveSampleSize(x.data(), x.size()) / expected, 1.0, 0.1);
}

TEST(EffectiveSampleSizeTest, StridedAccessReadsOneCoordinate) {
  Rng rng(7);
  std::vector<double> x(2 * 5000);
  for (size_t i = 0; i < 5000; ++i) {
    x[2 * i] = rng.Normal();
    x[2 * i + 1] = 1.0;  // constant coordinate
  }
  EXPECT_NEAR(EffectiveSampleSize(x.data(), 5000, 2) / 5000.0, 1.0, 0.1);
  EXPECT_EQ(EffectiveSampleSize(x.data() + 1, 5000, 2), 5000.0);
}

}  // namespace
}  // namespace rummage
