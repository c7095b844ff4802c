// The learning curve of a suite whose prior learns online (benchmark/runner/prior_learning.h): items moved against
// the domains a sequence has searched, per policy and target, averaged over the sequences in bins of domains, with
// the range over sequences as its band; and per policy the mean over the first and the last domains of a sequence.
// Fixed-prior policies of the suite get their curves too, on the same domains, so the learner is compared with them
// pair by pair.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rummage {

struct LearningCurveInput {
  int sequences = 1, domains_per_sequence = 1;
  std::vector<std::string> policies, targets;  // labels, in the suite's order
  // (target label, policy label) -> domain -> items moved (trials that never found the target are left out)
  std::map<std::pair<std::string, std::string>, std::map<int, double>> moved;
};

// {"sequences", "domains_per_sequence", "bin", "window", "curves": {policy: {target: [{"from", "mean", "low",
// "high"}]}}, "policies": [{"label", "first_mean", "last_mean", "last_sequences": [...]}]}: "first"/"last" are the
// first and the last `window` domains of every sequence (window = min(100, half a sequence)), over both targets.
nlohmann::json LearningCurve(const LearningCurveInput& input);

}  // namespace rummage
