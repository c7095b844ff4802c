// Submitting a sharded suite as a Slurm job array: one array task per shard that is not complete yet, each
// running `rummage bench run SUITE -o DIR --shard $SLURM_ARRAY_TASK_ID/N` (benchmark/runner/shards.h), so running
// the submission again submits only what is left, and those shards resume.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/options.h"

namespace rummage {

struct SlurmOptions {
  int shards = 1;             // N, [1, ShardSpec::kMaxShards]
  std::string partition;      // --partition (empty = the cluster's default)
  std::string time;           // --time, e.g. 02:00:00 (empty = the partition's default)
  int cpus_per_task = 1;      // [1, 256]: each shard's --threads
  int gpus_per_task = 0;      // [0, 16]
  int max_running = 0;        // the array's %K throttle; 0 = no limit
  std::vector<std::string> plugins;
  bool require_gpu = false;   // each shard's bench run --require-gpu
  std::optional<OptionProblem> Problem() const;  // the first bad field, by its flag's name ("cpus-per-task")
};

// The shards of DIR that are not complete (every shard when DIR has none yet). Throws InputError if DIR holds the
// shards of another N.
std::vector<int> IncompleteShards(const std::string& dir, int shards);

// The sbatch script for those shards. rummage, suite and dir should be absolute paths (the tasks start elsewhere).
std::string SlurmScript(const std::string& rummage, const std::string& suite, const std::string& dir,
                        const std::string& job_name, const SlurmOptions& options, const std::vector<int>& shards);

}  // namespace rummage
