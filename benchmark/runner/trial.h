// One trial: a domain, a target and a policy, run until the target is seen (or the removal budget runs out),
// recorded as key/value properties like OMPL's benchmark runs.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmark/runner/suite.h"
#include "env/kitchen_domains.h"
#include "inference/composition_prior.h"
#include "planners/policy_registry.h"

namespace rummage {

struct TrialKey {
  int domain = 0;
  int target = 0;  // index into Suite::targets
  int policy = 0;  // index into Suite::policies
  // Position in the suite's trial order (domain-major, so a partial run covers every policy evenly).
  size_t Index(const Suite& suite) const;
  static TrialKey FromIndex(const Suite& suite, size_t index);
};

// Everything trials share read-only: the suite, its generator and the prior fitted once from its training
// containers.
struct SuiteSetup {
  const Suite& suite;
  const PolicyRegistry& registry;
  KitchenDomainGenerator generator;
  CompositionPrior prior;

  SuiteSetup(const Suite& suite, const PolicyRegistry& registry);
  uint64_t TrialSeed(const TrialKey& key) const;

  // MuJoCo suites: which redraw of (domain, target) hides the target from the rendered view, found by the first
  // policy's trial and reused by the others (trials of one domain run on several threads, hence the lock).
  std::optional<uint64_t> HiddenAttempt(int domain, int target) const;
  void RememberHiddenAttempt(int domain, int target, uint64_t attempt) const;

 private:
  mutable std::mutex hidden_mutex_;
  mutable std::map<std::pair<int, int>, uint64_t> hidden_attempts_;
};

// Runs one trial; the JSON record holds everything but wall-clock times in deterministic fields and puts times
// under "timing", so records compare equal across runs and thread counts once "timing" is dropped.
nlohmann::json RunTrial(const SuiteSetup& setup, const TrialKey& key);

}  // namespace rummage
