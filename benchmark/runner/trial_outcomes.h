// How trials ended, tallied: statuses (found, gave_up, policy_failure, ...), refusals by kind, and the most common
// reasons each status that is not "found" gave. The report shows it per policy and target, `bench run` in its
// summary line, so a policy that throws is never hidden behind "30 of 30 trials done" and "0.0 % found".
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "benchmark/runner/trial_record.h"

namespace rummage {

// Whether a trial that ended so ended by the search itself (found, false_detection, gave_up, budget), not by a
// fault outside it (policy_error, policy_failure, stalled, physics_unstable, not_run): the latter make
// `rummage episode` exit non-zero.
bool EndedBySearch(EpisodeStatus status);

class TrialOutcomes {
 public:
  void Add(const TrialRecord& record);
  void Add(const TrialOutcomes& other);

  size_t trials() const { return trials_; }
  int Count(EpisodeStatus status) const;
  // "28 found, 2 policy_failure (the policy threw: out of ideas)": statuses in EpisodeStatus order, each status but
  // found with its most common reason.
  std::string Text() const;
  // {"statuses": {name: trials}, "refusals": {kind: count}, "reasons": [{"status", "reason", "trials"}, ...]}, the
  // reasons most common first, at most kReasonsShown per status.
  nlohmann::json ToJson() const;
  static constexpr int kReasonsShown = 3;

 private:
  size_t trials_ = 0;
  std::map<EpisodeStatus, int> statuses_;
  std::map<std::string, int> refusals_;
  std::map<EpisodeStatus, std::map<std::string, int>> reasons_;  // status -> reason -> trials
};

}  // namespace rummage
