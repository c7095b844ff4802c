#include "benchmark/runner/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/random.h"

namespace rummage {

double SortedPercentile(const std::vector<double>& sorted, double q) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (sorted.empty()) return kNever;
  const double position = q / 100.0 * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(position)), hi = std::min(lo + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lo);
  if (fraction == 0.0) return sorted[lo];
  if (std::isinf(sorted[hi]) || std::isinf(sorted[lo])) return kNever;
  return sorted[lo] + fraction * (sorted[hi] - sorted[lo]);
}

namespace {

// The median as SortedPercentile(·, 50) gives it, in linear time (values is reordered).
double Median(std::vector<double>& values) {
  const size_t n = values.size(), mid = (n - 1) / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double lower = values[mid];
  if (n % 2 == 1) return lower;
  const double upper = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(mid) + 1, values.end());
  if (std::isinf(lower) || std::isinf(upper)) return std::numeric_limits<double>::infinity();
  return lower + 0.5 * (upper - lower);
}

Interval Quantiles(std::vector<double>& statistics, double level) {
  std::sort(statistics.begin(), statistics.end());
  const double tail = 50.0 * (1.0 - level);
  return {SortedPercentile(statistics, tail), SortedPercentile(statistics, 100.0 - tail)};
}

void Check(int resamples, double level) {
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be at least 1");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("bootstrap: level must be in (0, 1)");
}

}  // namespace

namespace {

// The level interval of statistic(resample) over `resamples` resamples of values, drawn with replacement.
template <typename Statistic>
Interval Bootstrap(const std::vector<double>& values, int resamples, uint64_t seed, double level, Statistic statistic) {
  Check(resamples, level);
  if (values.empty()) throw std::invalid_argument("bootstrap: no values");
  Rng rng(seed);
  std::vector<double> resample(values.size()), statistics;
  statistics.reserve(static_cast<size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (double& v : resample) v = values[rng.Below(values.size())];
    statistics.push_back(statistic(resample));
  }
  return Quantiles(statistics, level);
}

}  // namespace

Interval BootstrapMedian(const std::vector<double>& values, int resamples, uint64_t seed, double level) {
  return Bootstrap(values, resamples, seed, level, [](std::vector<double>& resample) { return Median(resample); });
}

Interval BootstrapPercentile(const std::vector<double>& values, double q, int resamples, uint64_t seed, double level) {
  return Bootstrap(values, resamples, seed, level, [q](std::vector<double>& resample) {
    std::sort(resample.begin(), resample.end());
    return SortedPercentile(resample, q);
  });
}

Interval BootstrapMean(const std::vector<double>& values, int resamples, uint64_t seed, double level) {
  return Bootstrap(values, resamples, seed, level, [](std::vector<double>& resample) {
    double sum = 0.0;
    for (double v : resample) sum += v;
    return sum / static_cast<double>(resample.size());
  });
}

PairedComparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b, int resamples,
                               uint64_t seed, double level) {
  Check(resamples, level);
  if (a.size() != b.size() || a.empty()) throw std::invalid_argument("bootstrap: pairs must be non-empty and match");
  std::vector<int> sign(a.size());  // +1: A moved fewer
  PairedComparison out;
  out.domains = a.size();
  for (size_t i = 0; i < a.size(); ++i) {
    sign[i] = a[i] < b[i] ? 1 : b[i] < a[i] ? -1 : 0;  // never == never is a tie
    out.a_fewer += sign[i] > 0;
    out.b_fewer += sign[i] < 0;
  }
  const double n = static_cast<double>(a.size());
  out.a_fewer /= n;
  out.b_fewer /= n;
  Rng rng(seed);
  std::vector<double> margins;
  margins.reserve(static_cast<size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    long sum = 0;
    for (size_t i = 0; i < a.size(); ++i) sum += sign[rng.Below(a.size())];
    margins.push_back(static_cast<double>(sum) / n);
  }
  out.margin = Quantiles(margins, level);
  return out;
}

}  // namespace rummage
