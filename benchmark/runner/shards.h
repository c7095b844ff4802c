// A suite split into N shards that run anywhere (e.g. the tasks of a Slurm job array) and are merged into one
// result. Shards are whole (domain, target) groups, dealt round-robin, so a group's hidden-target redraw search
// is done once, and every shard gets early and late domains alike. Shard K of N writes its own results directory,
// DIR/shard-K-of-N (context.json and trials.jsonl, resumed like a whole run): shards never share a file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rummage {

struct ShardSpec {
  static constexpr int kMaxShards = 10000;
  int index = 0, count = 1;  // shard `index` of `count` (0/1 is the whole suite, in a shard directory all the same)
  // "K/N" with 0 <= K < N <= kMaxShards. Throws InputError(source, "", ...).
  static ShardSpec Parse(const std::string& text, const std::string& source);
  // Whether trial `trial` (suite order, domain-major) of a suite with `policies` policies belongs to this shard.
  bool Holds(size_t trial, size_t policies) const;
  // Where this shard's results go inside the run's directory.
  std::string Dir(const std::string& dir) const;
};

struct ShardProgress {
  int index = 0;
  size_t done = 0, total = 0;
  enum class State { kMissing, kRunning, kPartial, kComplete } state = State::kMissing;
};
const char* ShardStateName(ShardProgress::State state);  // "missing", "running", "partial", "complete"

// N of the shard directories in DIR (DIR/shard-K-of-N), 0 if there are none (or no DIR); throws InputError if
// their N differ.
int ShardCount(const std::string& dir);

// The shards of DIR (DIR/shard-K-of-N), all of one N; throws InputError if there are none or their N differ.
std::vector<ShardProgress> ShardStatus(const std::string& dir);

struct MergeSummary {
  int shards = 0;
  size_t trials = 0;
};
// Checks that DIR has every shard of one N, all of the same suite (suite_hash), that every record is in the shard
// that should hold it and that no trial is missing or recorded twice; then writes DIR/context.json and
// DIR/trials.jsonl (records in trial order), which bench report reads as a single run's. Throws InputError naming
// the missing shards, the shard and line of a bad record, or the missing trials; writes nothing then.
MergeSummary MergeShards(const std::string& dir);

}  // namespace rummage
