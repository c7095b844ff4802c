// A suite split into N shards that run anywhere (e.g. the tasks of a Slurm job array) and are merged into one
// result. Shards are whole (domain, target) groups, dealt round-robin, so a group's hidden-target redraw search
// is done once, and every shard gets early and late domains alike; in a suite whose prior learns online they are
// whole learning sequences instead (benchmark/runner/prior_learning.h), so that no sequence is cut. Shard K of N writes its own results directory,
// DIR/shard-K-of-N (context.json and trials.jsonl, resumed like a whole run): shards never share a file.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rummage {

// What shards deal out: a trial's unit is its (domain, target) group, or its learning sequence.
struct ShardUnits {
  size_t policies = 1, targets = 1;
  size_t domains_per_sequence = 0;  // 0: not a learning suite
  size_t Of(size_t trial) const;
  // From a run's context.json ("suite", and "learning" for a learning suite); throws InputError.
  static ShardUnits FromContext(const nlohmann::json& context, const std::string& path);
};

struct ShardSpec {
  static constexpr int kMaxShards = 10000;
  int index = 0, count = 1;  // shard `index` of `count` (0/1 is the whole suite, in a shard directory all the same)
  // "K/N" with 0 <= K < N <= kMaxShards. Throws InputError(source, "", ...).
  static ShardSpec Parse(const std::string& text, const std::string& source);
  // Whether trial `trial` (suite order, domain-major) of a suite with `policies` policies belongs to this shard.
  bool Holds(size_t trial, size_t policies) const { return Holds(trial, ShardUnits{policies, 1, 0}); }
  bool Holds(size_t trial, const ShardUnits& units) const;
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
// that should hold it and that no trial is missing or recorded twice, and, in a learning suite, that every learning
// sequence ran whole and in order (each trial's prior was fitted to the containers its predecessors left known); then writes DIR/context.json and
// DIR/trials.jsonl (records in trial order), which bench report reads as a single run's. Throws InputError naming
// the missing shards, the shard and line of a bad record, or the missing trials; writes nothing then.
MergeSummary MergeShards(const std::string& dir);

}  // namespace rummage
