// The report's bootstrap intervals: they cover the truth at their level, separate a real difference between two
// policies and not noise, treat never-found trials as worse than any count, and are the same for the same seed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "benchmark/runner/bootstrap.h"
#include "core/random.h"

namespace rummage {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The share of `repeats` samples of `size` exponential(1) values whose interval (of `interval(values, seed)`)
// holds `truth`; every interval must have low <= high.
template <typename IntervalOf>
double Coverage(uint64_t rng_seed, int repeats, size_t size, double truth, IntervalOf interval) {
  Rng rng(rng_seed);
  int covered = 0;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> values(size);
    for (double& v : values) v = -std::log(rng.UniformPositive());
    const Interval ci = interval(values, static_cast<uint64_t>(r));
    EXPECT_LE(ci.low, ci.high);
    covered += ci.low <= truth && truth <= ci.high;
  }
  return static_cast<double>(covered) / repeats;
}

TEST(BootstrapTest, MedianIntervalCoversTheTrueMedianAtItsLevel) {
  // Exponential: median ln 2.
  const double coverage = Coverage(1, 400, 101, std::log(2.0), [](const std::vector<double>& v, uint64_t seed) {
    return BootstrapMedian(v, 500, seed);
  });
  EXPECT_GT(coverage, 0.90);
  EXPECT_LT(coverage, 0.99);
}

// The 90th percentile's interval: an exponential's, ln 10, inside it at about its level (400 values, so the tail
// is sampled well enough for the percentile bootstrap).
TEST(BootstrapTest, PercentileIntervalCoversTheTruePercentileAtItsLevel) {
  const double coverage = Coverage(3, 300, 401, std::log(10.0), [](const std::vector<double>& v, uint64_t seed) {
    return BootstrapPercentile(v, 90, 400, seed);
  });
  EXPECT_GT(coverage, 0.89);
  EXPECT_LT(coverage, 0.99);
  // Past the trials that were found, the percentile is never.
  EXPECT_EQ(BootstrapPercentile({1, kNever, kNever, kNever}, 90, 50, 1).low, kNever);
}

// The cost columns' interval: the true mean of an exponential (1) inside it at about its level.
TEST(BootstrapTest, MeanIntervalCoversTheTrueMeanAtItsLevel) {
  const double coverage = Coverage(2, 400, 101, 1.0, [](const std::vector<double>& v, uint64_t seed) {
    return BootstrapMean(v, 500, seed);
  });
  EXPECT_GT(coverage, 0.90);
  EXPECT_LT(coverage, 0.99);
  EXPECT_EQ(BootstrapMean({2, 2, 2}, 50, 1).low, 2.0);
  EXPECT_THROW(BootstrapMean({}, 50, 1), std::invalid_argument);
}

TEST(BootstrapTest, MedianOfCountsAndNeverFound) {
  EXPECT_EQ(BootstrapMedian({3, 3, 3, 3}, 100, 7).low, 3.0);
  EXPECT_EQ(BootstrapMedian({3, 3, 3, 3}, 100, 7).high, 3.0);
  // Mostly never found: the median is never in (almost) every resample.
  const Interval never = BootstrapMedian({1, 2, kNever, kNever, kNever, kNever, kNever, kNever, kNever}, 200, 7);
  EXPECT_TRUE(std::isinf(never.high));
  // An even count interpolates as SortedPercentile does: {1, 2} resamples to medians 1, 1.5 or 2.
  const Interval two = BootstrapMedian({1, 2}, 400, 3);
  EXPECT_EQ(two.low, 1.0);
  EXPECT_EQ(two.high, 2.0);
  EXPECT_EQ(SortedPercentile({1, 2}, 50), 1.5);
  EXPECT_TRUE(std::isinf(SortedPercentile({1, kNever}, 50)));
  EXPECT_EQ(SortedPercentile({1, 2, kNever}, 50), 2.0);
}

TEST(BootstrapTest, PairedComparisonSeparatesAShiftButNotNoise) {
  Rng rng(2);
  std::vector<double> a, b;
  for (int d = 0; d < 300; ++d) {
    const double base = 1.0 + static_cast<double>(rng.Below(20));
    b.push_back(base);
    a.push_back(rng.Uniform() < 0.3 ? base - 1.0 : base);  // A moves one fewer on 30 % of the domains
  }
  const PairedComparison shift = ComparePaired(a, b, 1000, 5);
  EXPECT_EQ(shift.domains, 300u);
  EXPECT_GT(shift.a_fewer, 0.2);
  EXPECT_EQ(shift.b_fewer, 0.0);
  EXPECT_GT(shift.margin.low, 0.0);
  const PairedComparison reversed = ComparePaired(b, a, 1000, 5);
  EXPECT_LT(reversed.margin.high, 0.0);

  int separated = 0;
  constexpr int kRepeats = 200;
  for (int r = 0; r < kRepeats; ++r) {  // two policies alike: the interval holds 0 about 95 % of the time
    std::vector<double> x(150), y(150);
    for (size_t i = 0; i < x.size(); ++i) {
      x[i] = static_cast<double>(rng.Below(10));
      y[i] = static_cast<double>(rng.Below(10));
    }
    const PairedComparison noise = ComparePaired(x, y, 500, static_cast<uint64_t>(r));
    separated += noise.margin.low > 0.0 || noise.margin.high < 0.0;
  }
  EXPECT_LT(separated, kRepeats / 10);
}

TEST(BootstrapTest, NeverFoundLosesToAnyCountAndTiesWithNever) {
  const PairedComparison c = ComparePaired({kNever, 5, kNever}, {40, kNever, kNever}, 100, 1);
  EXPECT_DOUBLE_EQ(c.a_fewer, 1.0 / 3);
  EXPECT_DOUBLE_EQ(c.b_fewer, 1.0 / 3);
}

TEST(BootstrapTest, SameSeedSameIntervalAndBadArgumentsAreRefused) {
  const std::vector<double> values = {1, 4, 2, 8, 5, 7, 1, 1, 3, 9, 12, 2};
  EXPECT_EQ(BootstrapMedian(values, 300, 11).low, BootstrapMedian(values, 300, 11).low);
  EXPECT_EQ(BootstrapMedian(values, 300, 11).high, BootstrapMedian(values, 300, 11).high);
  EXPECT_THROW(BootstrapMedian({}, 100, 1), std::invalid_argument);
  EXPECT_THROW(BootstrapMedian(values, 0, 1), std::invalid_argument);
  EXPECT_THROW(BootstrapMedian(values, 100, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(ComparePaired({1, 2}, {1}, 100, 1), std::invalid_argument);
  EXPECT_THROW(ComparePaired({}, {}, 100, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rummage
