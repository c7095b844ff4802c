// How well predicted probabilities match what was true, for the report: the expected calibration error over 10
// equal bins of the prediction (the reliability diagram's bins, which the plot script draws the same way) and the
// Brier score (mean squared difference between prediction and outcome, 0 is perfect, 0.25 is a constant 0.5).
#pragma once

#include <cstddef>
#include <vector>

namespace rummage {

struct CalibrationStats {
  size_t pairs = 0;
  double ece = 0, brier = 0;  // 0 without pairs
};

// predicted[i] in [0, 1] against truth[i] in {0, 1}; the two have the same length.
double ExpectedCalibrationError(const std::vector<double>& predicted, const std::vector<int>& truth);
double BrierScore(const std::vector<double>& predicted, const std::vector<int>& truth);
CalibrationStats Calibration(const std::vector<double>& predicted, const std::vector<int>& truth);

}  // namespace rummage
