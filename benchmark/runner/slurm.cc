#include "benchmark/runner/slurm.h"

#include <fmt/format.h>

#include <filesystem>
#include <string_view>

#include "benchmark/runner/shards.h"
#include "core/error.h"

namespace rummage {
namespace {

// A word for the shell, in single quotes.
std::string Quote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

constexpr size_t kMaxSlurmWord = 256;  // Slurm's own names are far shorter; the bound keeps the script readable

// Letters, digits and the punctuation Slurm's partition and time formats use: no spaces, quotes or newlines.
bool IsSlurmWord(const std::string& word) {
  if (word.size() > kMaxSlurmWord) return false;
  for (const char c : word) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    std::string_view("_.,:+-").find(c) != std::string_view::npos;
    if (!ok) return false;
  }
  return true;
}

// Slurm shows job names in squeue: keep letters, digits and _.-, up to kMaxSlurmWord characters.
std::string JobName(const std::string& name) {
  std::string out = name.substr(0, kMaxSlurmWord);
  for (char& c : out) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
                    c == '-';
    if (!ok) c = '_';
  }
  return out;
}

// "0-3,5,7-8" for sorted indices.
std::string ArraySpec(const std::vector<int>& shards) {
  std::string spec;
  for (size_t i = 0; i < shards.size();) {
    size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    spec += (spec.empty() ? "" : ",") + std::to_string(shards[i]) + (j > i ? "-" + std::to_string(shards[j]) : "");
    i = j + 1;
  }
  return spec;
}

}  // namespace

std::optional<OptionProblem> SlurmOptions::Problem() const {
  if (shards < 1 || shards > ShardSpec::kMaxShards) {
    return OptionProblem{"shards", "shards must be in [1, " + std::to_string(ShardSpec::kMaxShards) + "]"};
  }
  if (cpus_per_task < 1 || cpus_per_task > 256) return OptionProblem{"cpus-per-task", "cpus per task must be in [1, 256]"};
  if (gpus_per_task < 0 || gpus_per_task > 16) return OptionProblem{"gpus-per-task", "gpus per task must be in [0, 16]"};
  if (max_running < 0) return OptionProblem{"max-running", "max running must be 0 (no limit) or more"};
  // Written into #SBATCH lines: no spaces, quotes or newlines. Checked with a plain loop: libstdc++'s std::regex
  // recursed once per character, and a 100 000-letter partition overflowed the stack.
  if (!IsSlurmWord(partition)) {
    return OptionProblem{"partition", fmt::format("partition names letters, digits and _.,:+- only, at most {} characters",
                                                  kMaxSlurmWord)};
  }
  if (!IsSlurmWord(time)) {
    return OptionProblem{"time", fmt::format("time is Slurm's format, e.g. 02:00:00 or 1-00:00:00, at most {} characters",
                                             kMaxSlurmWord)};
  }
  return std::nullopt;
}

std::vector<int> IncompleteShards(const std::string& dir, int shards) {
  std::vector<int> left;
  const int found = ShardCount(dir);  // refuses a directory of mixed splits
  if (found == 0) {
    for (int k = 0; k < shards; ++k) left.push_back(k);
    return left;
  }
  if (found != shards) {
    throw InputError(dir, "", fmt::format("holds the shards of a {}-way split, not {}; use another directory", found,
                                          shards));
  }
  for (const ShardProgress& p : ShardStatus(dir)) {
    if (p.state != ShardProgress::State::kComplete) left.push_back(p.index);
  }
  return left;
}

std::string SlurmScript(const std::string& rummage, const std::string& suite, const std::string& dir,
                        const std::string& job_name, const SlurmOptions& options, const std::vector<int>& shards) {
  std::string script = "#!/bin/bash\n# Written by `rummage bench slurm`: one array task per shard not yet complete.\n";
  script += "#SBATCH --job-name=" + JobName(job_name) + "\n";
  script += "#SBATCH --array=" + ArraySpec(shards) +
            (options.max_running > 0 ? "%" + std::to_string(options.max_running) : "") + "\n";
  script += "#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_task) + "\n";
  script += "#SBATCH --output=" + dir + "/slurm/shard-%a.log\n";
  if (!options.partition.empty()) script += "#SBATCH --partition=" + options.partition + "\n";
  if (!options.time.empty()) script += "#SBATCH --time=" + options.time + "\n";
  if (options.gpus_per_task > 0) script += "#SBATCH --gpus-per-task=" + std::to_string(options.gpus_per_task) + "\n";
  script += "set -euo pipefail\n";
  script += "exec " + Quote(rummage) + " bench run " + Quote(suite) + " -o " + Quote(dir) + " --shard \"${SLURM_ARRAY_TASK_ID}/" +
            std::to_string(options.shards) + "\" --threads \"${SLURM_CPUS_PER_TASK:-1}\" --no-progress";
  for (const std::string& plugin : options.plugins) script += " --plugin " + Quote(plugin);
  if (options.require_gpu) script += " --require-gpu";
  return script + "\n";
}

}  // namespace rummage
