// Percentile-bootstrap intervals for the report: a policy's median items moved (resampling its trials) and the
// ordering of two policies run on the same domains (resampling domains, so each pair stays together). Seeded, so a
// report is the same every time it is written. Values are items moved; infinity means never found and sorts last.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rummage {

struct Interval {
  double low = 0, high = 0;
};

// Linear-interpolated percentile q (0..100) of sorted values; infinite if it falls among infinite values.
double SortedPercentile(const std::vector<double>& sorted, double q);

// The level (e.g. 0.95) percentile-bootstrap interval of the median of values, over `resamples` resamples.
// values must not be empty.
Interval BootstrapMedian(const std::vector<double>& values, int resamples, uint64_t seed, double level = 0.95);

// The same for percentile q (0..100) of values, as SortedPercentile computes it (e.g. the 90th: "90 % of trials
// within k").
Interval BootstrapPercentile(const std::vector<double>& values, double q, int resamples, uint64_t seed,
                             double level = 0.95);

// The same for the mean of finite values (costs, robot seconds); values must not be empty.
Interval BootstrapMean(const std::vector<double>& values, int resamples, uint64_t seed, double level = 0.95);

// a[i] and b[i] are two policies' items moved on domain i.
struct PairedComparison {
  size_t domains = 0;
  double a_fewer = 0, b_fewer = 0;  // fractions of the domains where one moved fewer items (both never: a tie)
  // Of a_fewer - b_fewer over resampled domains: wholly below 0, B moves fewer; wholly above, A does.
  Interval margin;
};
PairedComparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b, int resamples,
                               uint64_t seed, double level = 0.95);

}  // namespace rummage
