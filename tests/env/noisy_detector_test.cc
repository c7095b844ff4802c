// The noisy detector on its own (env/noisy_detector.h): its rates, the type it keeps, its seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "env/noisy_detector.h"

namespace rummage {
namespace {

TEST(NoisyDetectorTest, APerfectDetectorNeverMissesAndReportsTheTrueType) {
  NoisyDetector detector(0.0, 0.0, 5);
  detector.Reset(7, 100);
  for (int o = 0; o < 100; ++o) {
    EXPECT_FALSE(detector.Misses());
    EXPECT_EQ(detector.ReportedType(o, o % 5), o % 5);
  }
}

TEST(NoisyDetectorTest, MissesAndConfusionsComeAtTheirRatesAndAConfusionIsAnotherTypeKeptFromThenOn) {
  const double miss_rate = 0.3, confusion_rate = 0.2;
  const int n = 20000, types = 4;
  NoisyDetector detector(miss_rate, confusion_rate, types);
  detector.Reset(11, n);
  int misses = 0, confused = 0;
  std::vector<int> wrong_as(types, 0);
  for (int o = 0; o < n; ++o) {
    misses += detector.Misses();
    const int truth = o % types, reported = detector.ReportedType(o, truth);
    ASSERT_GE(reported, 0);
    ASSERT_LT(reported, types);
    if (reported != truth) {
      ++confused;
      ++wrong_as[static_cast<size_t>(reported)];
    }
    // Asked again, the first report stands, whatever the true type is said to be.
    EXPECT_EQ(detector.ReportedType(o, (truth + 1) % types), reported);
  }
  // Binomial: 5 standard deviations either side.
  const auto near = [&](int count, double p) { return std::abs(count - n * p) < 5.0 * std::sqrt(n * p * (1 - p)); };
  EXPECT_TRUE(near(misses, miss_rate)) << misses;
  EXPECT_TRUE(near(confused, confusion_rate)) << confused;
  // The wrong type is drawn uniformly from the others: each type is the wrong one about equally often.
  for (int t = 0; t < types; ++t) EXPECT_TRUE(near(wrong_as[static_cast<size_t>(t)] * 4, confusion_rate)) << t;
}

TEST(NoisyDetectorTest, TheSameSeedGivesTheSameDrawsAndResetForgetsTheReportedTypes) {
  const auto draws = [](NoisyDetector& d, uint64_t seed) {
    d.Reset(seed, 50);
    std::vector<int> out;
    for (int o = 0; o < 50; ++o) out.push_back(d.Misses() * 100 + d.ReportedType(o, 1));
    return out;
  };
  NoisyDetector a(0.5, 0.5, 3), b(0.5, 0.5, 3);
  EXPECT_EQ(draws(a, 3), draws(b, 3));
  EXPECT_NE(draws(a, 3), draws(a, 4));
  EXPECT_EQ(draws(a, 3), draws(a, 3));  // Reset starts over: no type kept from the last episode
}

TEST(NoisyDetectorTest, WithOneTypeThereIsNothingToConfuseItWith) {
  NoisyDetector detector(0.0, 1.0, 1);
  detector.Reset(1, 10);
  for (int o = 0; o < 10; ++o) EXPECT_EQ(detector.ReportedType(o, 0), 0);
}

}  // namespace
}  // namespace rummage
