#include "inference/contents_estimate.h"

#include <stdexcept>

namespace rummage {

ContentsEstimate EstimateContents(const PosteriorSamples& samples, const PackingSpace& space, Rng& rng,
                                  bool keep_configurations) {
  const int T = samples.num_types;
  if (space.num_templates() != T) throw std::invalid_argument("EstimateContents: one template per type is needed");
  const int n = samples.num_samples();
  ContentsEstimate estimate;
  estimate.num_samples = n;
  estimate.p_in.assign(static_cast<size_t>(T), 0.0);
  const Eigen::VectorXd mean = samples.Mean();
  estimate.theta_mean.assign(mean.data(), mean.data() + T);
  if (keep_configurations) estimate.configurations.resize(static_cast<size_t>(n));

  Packer packer(space);
  std::vector<int> present(static_cast<size_t>(T), -1);  // sample index at which the type was last seen
  std::vector<double> cumulative(static_cast<size_t>(T));
  long packed_total = 0;
  for (int s = 0; s < n; ++s) {
    const double* theta = samples.sample(s);
    double running = 0.0;
    for (int t = 0; t < T; ++t) cumulative[static_cast<size_t>(t)] = running += theta[t];
    packer.Reset();
    Placement placement;
    while (true) {
      const double u = rng.Uniform() * running;
      int type = 0;
      while (type < T - 1 && cumulative[static_cast<size_t>(type)] <= u) ++type;
      if (!packer.TryPlace(type, &placement)) break;
      ++packed_total;
      if (present[static_cast<size_t>(type)] != s) {
        present[static_cast<size_t>(type)] = s;
        estimate.p_in[static_cast<size_t>(type)] += 1.0;
      }
      if (keep_configurations) estimate.configurations[static_cast<size_t>(s)].push_back(placement);
    }
  }
  if (n > 0) {
    for (double& p : estimate.p_in) p /= n;
    estimate.expected_hidden = static_cast<double>(packed_total) / n;
  }
  return estimate;
}

}  // namespace rummage
