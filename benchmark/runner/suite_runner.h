// Runs a suite's trials on several threads into a results directory, resuming where an earlier run stopped.
#pragma once

#include <optional>
#include <string>

#include "benchmark/runner/shards.h"
#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial_outcomes.h"
#include "benchmark/runner/trial.h"
#include "benchmark/runner/trial_selection.h"
#include "planners/policy_registry.h"

namespace rummage {

struct RunOptions {
  static constexpr int kMaxThreads = 256;
  std::string output_dir;     // required
  int threads = 0;            // worker threads, [0, kMaxThreads]; 0 = all cores
  bool progress = true;       // progress bar on stderr
  size_t stop_after = 0;      // stop once this many new trials are done (0 = run all); for tests of resuming
  TrialObserverFactory observe;  // watches the trials it chooses (videos); empty = none
  // The trials `observe` films, so the summary can say which of them were done before this run (and so not filmed).
  std::optional<TrialSelection> filmed;
  std::optional<ShardSpec> shard;  // run only this shard, into output_dir/shard-K-of-N (benchmark/runner/shards.h)
  bool require_gpu = false;   // a rendered world rendering in software is an error (before anything is written)
  std::optional<OptionProblem> Problem() const;  // keyed "output_dir" or "threads"
};

struct RunSummary {
  size_t total = 0, already_done = 0, ran = 0;  // of the shard's trials when sharded
  bool interrupted = false;   // Ctrl-C / SIGTERM: completed trials are kept, rerun to resume
  double seconds = 0.0;
  TrialOutcomes outcomes;  // of the trials this run ran (not those already done)
  size_t filmed_already_done = 0;  // of RunOptions::filmed: done before this run, so not filmed
};

// The context block: suite, hash, git revision, library versions, host, thread count.
nlohmann::json RunContext(const Suite& suite, int threads);

RunSummary RunSuite(const Suite& suite, const PolicyRegistry& registry, const RunOptions& options);

}  // namespace rummage
