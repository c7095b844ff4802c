// The report's calibration numbers against values worked out by hand and against a sampled, calibrated forecaster.
#include "benchmark/runner/calibration.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/random.h"

namespace rummage {
namespace {

TEST(CalibrationTest, HandWorkedValues) {
  // A constant 0.5 on outcomes half of which happened: calibrated (ECE 0), Brier 0.25.
  const CalibrationStats half = Calibration({0.5, 0.5, 0.5, 0.5}, {0, 1, 1, 0});
  EXPECT_EQ(half.pairs, 4u);
  EXPECT_NEAR(half.ece, 0.0, 1e-12);
  EXPECT_NEAR(half.brier, 0.25, 1e-12);
  // Certain and right: 0 and 0. Certain and wrong: 1 and 1.
  EXPECT_NEAR(Calibration({1.0, 0.0}, {1, 0}).brier, 0.0, 1e-12);
  EXPECT_NEAR(Calibration({1.0, 0.0}, {0, 1}).ece, 1.0, 1e-12);
  EXPECT_NEAR(Calibration({1.0, 0.0}, {0, 1}).brier, 1.0, 1e-12);
  // Two bins: 0.05 (bin 0) never happens, 0.95 (bin 9) always does: ECE 0.05, Brier 0.0025.
  const CalibrationStats two = Calibration({0.05, 0.05, 0.95, 0.95}, {0, 0, 1, 1});
  EXPECT_NEAR(two.ece, 0.05, 1e-12);
  EXPECT_NEAR(two.brier, 0.0025, 1e-12);
  // Under-confident: 0.3 for what always happens, in one bin: ECE 0.7.
  EXPECT_NEAR(Calibration({0.3, 0.3}, {1, 1}).ece, 0.7, 1e-12);
  const CalibrationStats none = Calibration({}, {});
  EXPECT_EQ(none.pairs, 0u);
  EXPECT_EQ(none.ece, 0.0);
  EXPECT_EQ(none.brier, 0.0);
}

// Outcomes drawn with the predicted probability: the ECE shrinks towards 0 and the Brier score towards E[p (1 - p)].
TEST(CalibrationTest, ACalibratedForecasterScoresNearZeroAndItsExpectedBrier) {
  Rng rng(5);
  std::vector<double> p;
  std::vector<int> y;
  double expected_brier = 0;
  for (int i = 0; i < 200000; ++i) {
    p.push_back(rng.Uniform());
    y.push_back(rng.Uniform() < p.back() ? 1 : 0);
    expected_brier += p.back() * (1 - p.back());
  }
  expected_brier /= static_cast<double>(p.size());
  const CalibrationStats s = Calibration(p, y);
  EXPECT_LT(s.ece, 0.01);
  EXPECT_NEAR(s.brier, expected_brier, 0.005);
  // The same outcomes against the predictions squared: no longer calibrated.
  std::vector<double> squared;
  for (double v : p) squared.push_back(v * v);
  EXPECT_GT(Calibration(squared, y).ece, 0.1);
}

}  // namespace
}  // namespace rummage
