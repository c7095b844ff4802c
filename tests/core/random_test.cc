// The one generator: its stream is fixed by its seed on every machine (first draws checked against an independent
// implementation of xoshiro256++ seeded through splitmix64), and its distributions have the moments they claim.
#include "core/random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace rummage {
namespace {

TEST(RngTest, TheStreamIsXoshiro256PlusPlusSeededBySplitmix64) {
  // Computed outside this code base, from the algorithms' published definitions.
  Rng zero(0), answer(42);
  EXPECT_EQ(zero(), 0x53175d61490b23dfULL);
  EXPECT_EQ(zero(), 0x61da6f3dc380d507ULL);
  EXPECT_EQ(zero(), 0x5c0fdf91ec9a7bfcULL);
  EXPECT_EQ(answer(), 0xd0764d4f4476689fULL);
  EXPECT_EQ(answer(), 0x519e4174576f3791ULL);
  EXPECT_EQ(answer(), 0xfbe07cfb0c24ed8cULL);
}

TEST(RngTest, SameSeedSameDrawsReseedingStartsOver) {
  Rng a(7), b(7), c(8);
  std::vector<double> first;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal();
    first.push_back(x);
    EXPECT_EQ(x, b.Normal());
  }
  int same = 0;
  for (int i = 0; i < 100; ++i) same += c.Normal() == first[static_cast<size_t>(i)];
  EXPECT_EQ(same, 0);
  a.Normal();  // leaves a spare normal cached; Seed must drop it
  a.Seed(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Normal(), first[static_cast<size_t>(i)]) << i;
}

TEST(RngTest, MixSeedsIsOrderedAndMatchesItsDefinition) {
  EXPECT_EQ(MixSeeds(1, 2), 0x3706970b052f16b1ULL);
  EXPECT_EQ(MixSeeds(2, 1), 0x3fadb6bde9285e98ULL);
}

// Mean and variance of n draws within 5 standard errors of the distribution's.
template <typename Draw>
void ExpectMoments(Draw draw, double mean, double variance, int n = 200000) {
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    sum += x;
    sum2 += x * x;
  }
  const double m = sum / n, v = sum2 / n - m * m;
  EXPECT_NEAR(m, mean, 5.0 * std::sqrt(variance / n));
  EXPECT_NEAR(v, variance, 0.05 * variance + 1e-12);
}

TEST(RngTest, DistributionsHaveTheirMoments) {
  Rng rng(11);
  ExpectMoments([&] { return rng.Uniform(); }, 0.5, 1.0 / 12.0);
  ExpectMoments([&] { return rng.UniformPositive(); }, 0.5, 1.0 / 12.0);
  ExpectMoments([&] { return rng.Normal(); }, 0.0, 1.0);
  for (const double shape : {0.3, 1.0, 2.5, 9.0}) {
    ExpectMoments([&] { return rng.Gamma(shape); }, shape, shape);  // Gamma(k, 1): mean k, variance k
  }
}

TEST(RngTest, UniformsStayInTheirIntervals) {
  Rng rng(3);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.Uniform(), p = rng.UniformPositive();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_GT(p, 0.0);
    ASSERT_LE(p, 1.0);
  }
}

TEST(RngTest, BelowIsUniformOverItsRange) {
  Rng rng(5);
  constexpr int kBins = 7, kDraws = 70000;
  std::array<int, kBins> counts{};
  for (int i = 0; i < kDraws; ++i) {
    const uint64_t k = rng.Below(kBins);
    ASSERT_LT(k, static_cast<uint64_t>(kBins));
    ++counts[k];
  }
  double chi2 = 0.0;
  for (const int c : counts) chi2 += (c - kDraws / kBins) * (c - kDraws / kBins) / (kDraws / double{kBins});
  EXPECT_LT(chi2, 22.46);  // chi-square, 6 degrees of freedom: p = 0.001
  EXPECT_EQ(rng.Below(1), 0u);
}

}  // namespace
}  // namespace rummage
