#include "benchmark/runner/calibration.h"

#include <algorithm>
#include <cmath>

namespace rummage {

double ExpectedCalibrationError(const std::vector<double>& predicted, const std::vector<int>& truth) {
  constexpr int kBins = 10;
  std::vector<double> sum_p(kBins, 0.0), sum_y(kBins, 0.0), count(kBins, 0.0);
  for (size_t i = 0; i < predicted.size(); ++i) {
    const size_t b = static_cast<size_t>(std::clamp(static_cast<int>(predicted[i] * kBins), 0, kBins - 1));
    sum_p[b] += predicted[i];
    sum_y[b] += truth[i];
    count[b] += 1.0;
  }
  double ece = 0.0;
  for (size_t b = 0; b < kBins; ++b) {
    if (count[b] > 0) ece += count[b] / static_cast<double>(predicted.size()) * std::abs(sum_p[b] - sum_y[b]) / count[b];
  }
  return ece;
}

double BrierScore(const std::vector<double>& predicted, const std::vector<int>& truth) {
  if (predicted.empty()) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < predicted.size(); ++i) sum += (predicted[i] - truth[i]) * (predicted[i] - truth[i]);
  return sum / static_cast<double>(predicted.size());
}

CalibrationStats Calibration(const std::vector<double>& predicted, const std::vector<int>& truth) {
  return {predicted.size(), ExpectedCalibrationError(predicted, truth), BrierScore(predicted, truth)};
}

}  // namespace rummage
