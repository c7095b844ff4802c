#include "benchmark/runner/learning_curve.h"

#include <algorithm>
#include <cmath>

namespace rummage {
namespace {

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json LearningCurve(const LearningCurveInput& in) {
  const int length = in.domains_per_sequence;
  const int bin = std::max(1, length / 10);
  const int window = std::max(1, std::min(100, length / 2));
  nlohmann::json out = {{"sequences", in.sequences}, {"domains_per_sequence", length}, {"bin", bin}, {"window", window}};
  nlohmann::json curves = nlohmann::json::object(), rows = nlohmann::json::array();
  for (const std::string& policy : in.policies) {
    // Per sequence: the items of its first and last window, over the targets.
    std::vector<std::vector<double>> first(static_cast<size_t>(in.sequences)), last(first);
    for (const std::string& target : in.targets) {
      const auto it = in.moved.find({target, policy});
      if (it == in.moved.end()) continue;
      // Per bin, per sequence, the items of its domains.
      std::vector<std::vector<std::vector<double>>> bins(
          static_cast<size_t>((length + bin - 1) / bin), std::vector<std::vector<double>>(static_cast<size_t>(in.sequences)));
      for (const auto& [domain, items] : it->second) {
        const int sequence = domain / length, at = domain % length;
        if (sequence >= in.sequences) continue;
        bins[static_cast<size_t>(at / bin)][static_cast<size_t>(sequence)].push_back(items);
        if (at < window) first[static_cast<size_t>(sequence)].push_back(items);
        if (at >= length - window) last[static_cast<size_t>(sequence)].push_back(items);
      }
      nlohmann::json points = nlohmann::json::array();
      for (size_t b = 0; b < bins.size(); ++b) {
        std::vector<double> means;
        for (const std::vector<double>& v : bins[b]) {
          if (!v.empty()) means.push_back(Mean(v));
        }
        if (means.empty()) continue;
        points.push_back({{"from", static_cast<int>(b) * bin},
                          {"mean", Mean(means)},
                          {"low", *std::min_element(means.begin(), means.end())},
                          {"high", *std::max_element(means.begin(), means.end())}});
      }
      curves[policy][target] = points;
    }
    std::vector<double> all_first, all_last, last_means;
    for (int s = 0; s < in.sequences; ++s) {
      all_first.insert(all_first.end(), first[static_cast<size_t>(s)].begin(), first[static_cast<size_t>(s)].end());
      all_last.insert(all_last.end(), last[static_cast<size_t>(s)].begin(), last[static_cast<size_t>(s)].end());
      if (!last[static_cast<size_t>(s)].empty()) last_means.push_back(Mean(last[static_cast<size_t>(s)]));
    }
    nlohmann::json per_sequence = nlohmann::json::array();
    for (double m : last_means) per_sequence.push_back(m);
    rows.push_back({{"label", policy},
                    {"first_mean", Number(Mean(all_first))},
                    {"last_mean", Number(Mean(all_last))},
                    {"last_sequences", per_sequence}});
  }
  out["curves"] = curves;
  out["policies"] = rows;
  return out;
}

}  // namespace rummage
