#include "benchmark/runner/shards.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string_view>
#include <map>

#include "benchmark/runner/results_store.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

// The number written in text, or -1 if text is not a plain decimal number of at most 9 digits.
int Number(const std::string& text) {
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit)) return -1;
  return std::stoi(text);
}

struct ShardDir {
  int index = 0, count = 0;
  std::string path;
};

// "shard-K-of-N" with K and N of 1 to 5 digits.
bool ParseShardDirName(const std::string& name, int* index, int* count) {
  size_t at = 0;
  const auto literal = [&](std::string_view word) {
    if (name.compare(at, word.size(), word) != 0) return false;
    at += word.size();
    return true;
  };
  const auto number = [&](int* value) {
    const size_t start = at;
    *value = 0;
    while (at < name.size() && at - start < 5 && name[at] >= '0' && name[at] <= '9') *value = *value * 10 + (name[at++] - '0');
    return at > start && (at == name.size() || name[at] < '0' || name[at] > '9');
  };
  return literal("shard-") && number(index) && literal("-of-") && number(count) && at == name.size();
}

std::vector<ShardDir> FindShards(const std::string& dir, bool none_ok = false) {
  std::vector<ShardDir> shards;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    int index = 0, count = 0;
    if (entry.is_directory() && ParseShardDirName(entry.path().filename().string(), &index, &count)) {
      shards.push_back({index, count, entry.path().string()});
    }
  }
  if (error && !(none_ok && error == std::errc::no_such_file_or_directory)) {
    throw InputError(dir, "", "cannot read the results directory: " + error.message());
  }
  if (shards.empty() && none_ok) return shards;
  if (shards.empty()) throw InputError(dir, "", "no shard directories (shard-K-of-N) here");
  for (const ShardDir& s : shards) {
    if (s.count != shards.front().count) {
      throw InputError(dir, "", "shards of different splits (" + std::to_string(s.count) + " and " +
                                    std::to_string(shards.front().count) + "); keep one split per directory");
    }
  }
  std::sort(shards.begin(), shards.end(), [](const ShardDir& a, const ShardDir& b) { return a.index < b.index; });
  return shards;
}

// Whether a run holds the shard's results lock right now.
bool Running(const std::string& trials_path) {
  const int fd = ::open(trials_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
  ::close(fd);
  return locked;
}

size_t ShardSize(const ShardSpec& shard, size_t trials_total, const ShardUnits& units) {
  size_t n = 0;
  for (size_t t = 0; t < trials_total; ++t) n += shard.Holds(t, units) ? 1 : 0;
  return n;
}

// Every (sequence, policy) of a learning suite ran in order, each trial's prior fitted to what the trials before it
// had: its prior_containers are its predecessor's plus the containers that one taught (a fixed prior's stay
// the same), so a sequence that was cut, reordered or run with another split shows here.
void CheckSequencesWhole(const std::string& dir, const ShardUnits& units,
                         const std::map<size_t, std::pair<int, size_t>>& learnt) {
  std::map<std::pair<size_t, size_t>, std::pair<size_t, size_t>> last;  // (sequence, policy) -> (trial, expected)
  for (const auto& [trial, counts] : learnt) {
    const std::pair<size_t, size_t> chain{units.Of(trial), trial % units.policies};
    const auto it = last.find(chain);
    if (it != last.end() && static_cast<size_t>(counts.first) != it->second.second) {
      throw InputError(dir, "", fmt::format("learning sequence {} of policy {} is not whole: trial {} searched with a "
                                            "prior fitted to {} containers, but the trials before it (to trial {}) "
                                            "left {}", chain.first, chain.second, trial, counts.first,
                                            it->second.first, it->second.second));
    }
    last[chain] = {trial, static_cast<size_t>(counts.first) + counts.second};
  }
}

}  // namespace

ShardSpec ShardSpec::Parse(const std::string& text, const std::string& source) {
  const size_t slash = text.find('/');
  ShardSpec spec;
  spec.index = slash == std::string::npos ? -1 : Number(text.substr(0, slash));
  spec.count = slash == std::string::npos ? -1 : Number(text.substr(slash + 1));
  if (spec.index < 0 || spec.count < 1) throw InputError(source, "", "'" + text + "' is not K/N (e.g. 3/16)");
  if (spec.count > kMaxShards) throw InputError(source, "", "at most " + std::to_string(kMaxShards) + " shards");
  if (spec.index >= spec.count) {
    throw InputError(source, "", "shard " + std::to_string(spec.index) + " of " + std::to_string(spec.count) +
                                     ": shards are numbered 0 to " + std::to_string(spec.count - 1));
  }
  return spec;
}

size_t ShardUnits::Of(size_t trial) const {
  const size_t group = trial / policies;
  return domains_per_sequence == 0 ? group : group / targets / domains_per_sequence;
}

ShardUnits ShardUnits::FromContext(const nlohmann::json& context, const std::string& path) {
  const JsonField root(context, path);
  ShardUnits units;
  units.policies = std::max<size_t>(root["suite"]["policies"].Size(), 1);
  units.targets = std::max<size_t>(root["suite"]["targets"].Size(), 1);
  if (root.Has("learning")) {
    units.domains_per_sequence = static_cast<size_t>(root["learning"]["domains_per_sequence"].AsNonNegativeInt());
    if (units.domains_per_sequence == 0) root["learning"]["domains_per_sequence"].Fail("expected at least 1");
  }
  return units;
}

bool ShardSpec::Holds(size_t trial, const ShardUnits& units) const {
  return units.Of(trial) % static_cast<size_t>(count) == static_cast<size_t>(index);
}

std::string ShardSpec::Dir(const std::string& dir) const {
  return dir + "/shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

int ShardCount(const std::string& dir) {
  const std::vector<ShardDir> shards = FindShards(dir, true);
  return shards.empty() ? 0 : shards.front().count;
}

const char* ShardStateName(ShardProgress::State state) {
  switch (state) {
    case ShardProgress::State::kMissing: return "missing";
    case ShardProgress::State::kRunning: return "running";
    case ShardProgress::State::kPartial: return "partial";
    case ShardProgress::State::kComplete: return "complete";
  }
  return "?";
}

std::vector<ShardProgress> ShardStatus(const std::string& dir) {
  const std::vector<ShardDir> found = FindShards(dir);
  const int count = found.front().count;
  std::vector<ShardProgress> out(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) out[static_cast<size_t>(k)].index = k;
  for (const ShardDir& s : found) {
    if (s.index >= count) continue;
    ShardProgress& p = out[static_cast<size_t>(s.index)];
    const std::string context_path = ResultsStore::ContextPath(s.path);
    std::error_code error;
    if (!std::filesystem::exists(context_path, error)) continue;  // made, nothing run yet
    const nlohmann::json context = ReadJsonFile(context_path);
    const JsonField root(context, context_path);
    const size_t total = static_cast<size_t>(root["trials_total"].AsNonNegativeInt());
    p.total = ShardSize(ShardSpec{s.index, count}, total, ShardUnits::FromContext(context, context_path));
    const std::string trials_path = ResultsStore::TrialsPath(s.path);
    p.done = ReadTrialRecords(trials_path, total).records.size();
    p.state = Running(trials_path) ? ShardProgress::State::kRunning
              : p.done >= p.total   ? ShardProgress::State::kComplete
                                    : ShardProgress::State::kPartial;
  }
  return out;
}

MergeSummary MergeShards(const std::string& dir) {
  const std::vector<ShardDir> found = FindShards(dir);
  const int count = found.front().count;
  std::vector<const ShardDir*> by_index(static_cast<size_t>(count), nullptr);
  for (const ShardDir& s : found) {
    if (s.index < count) by_index[static_cast<size_t>(s.index)] = &s;
  }
  std::string missing;
  for (int k = 0; k < count; ++k) {
    const ShardDir* s = by_index[static_cast<size_t>(k)];
    std::error_code error;
    if (s == nullptr || !std::filesystem::exists(ResultsStore::ContextPath(s->path), error)) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    }
  }
  if (!missing.empty()) throw InputError(dir, "", "shards missing: " + missing + " (of 0-" + std::to_string(count - 1) + ")");

  nlohmann::json context;
  std::string hash;
  size_t total = 0;
  ShardUnits units;
  std::map<size_t, nlohmann::json> records;  // trial -> record, in trial order
  std::map<size_t, std::pair<int, size_t>> learnt;  // trial -> (prior_containers, known containers)
  for (int k = 0; k < count; ++k) {
    const ShardDir& s = *by_index[static_cast<size_t>(k)];
    const std::string context_path = ResultsStore::ContextPath(s.path);
    const nlohmann::json shard_context = ReadJsonFile(context_path);
    const JsonField root(shard_context, context_path);
    if (k == 0) {
      context = shard_context;
      hash = root["suite_hash"].AsString();
      total = static_cast<size_t>(root["trials_total"].AsNonNegativeInt());
      units = ShardUnits::FromContext(shard_context, context_path);
    } else if (root["suite_hash"].AsString() != hash) {
      throw InputError(context_path, "suite_hash",
                       "shard " + std::to_string(k) + " ran another suite (" + root["suite_hash"].AsString() +
                           ", shard 0 ran " + hash + ")");
    }
    const std::string trials_path = ResultsStore::TrialsPath(s.path);
    const TrialRecordsFile file = ReadTrialRecords(trials_path, total);
    const ShardSpec spec{k, count};
    for (size_t i = 0; i < file.records.size(); ++i) {
      const TrialRecord& r = file.records[i];
      const std::string where = "line " + std::to_string(file.lines[i]) + ".trial";
      if (!spec.Holds(r.trial, units)) {
        throw InputError(trials_path, where, "trial " + std::to_string(r.trial) + " does not belong to shard " +
                                                 std::to_string(k) + " of " + std::to_string(count));
      }
      if (!records.emplace(r.trial, r.ToJson()).second) {
        throw InputError(trials_path, where, "trial " + std::to_string(r.trial) + " is recorded twice");
      }
      learnt[r.trial] = {r.prior_containers, r.learnt_containers.size()};
    }
  }
  if (records.size() != total) {
    std::string first;
    size_t shown = 0;
    for (size_t t = 0; t < total && shown < 5; ++t) {
      if (!records.count(t)) {
        first += (shown++ ? ", " : "") + std::to_string(t) + " (shard " +
                 std::to_string(units.Of(t) % static_cast<size_t>(count)) + ")";
      }
    }
    throw InputError(dir, "", std::to_string(total - records.size()) + " of " + std::to_string(total) +
                                  " trials have not run yet, e.g. " + first + "; resume those shards first");
  }
  if (units.domains_per_sequence > 0) CheckSequencesWhole(dir, units, learnt);
  // The merged directory reads as one run's: the shards' context without the shard, then every record in order.
  context.erase("shard");
  context["merged_shards"] = count;
  std::string lines;
  for (const auto& [trial, record] : records) lines += record.dump() + "\n";
  WriteFileAtomically(ResultsStore::TrialsPath(dir), lines);
  WriteFileAtomically(ResultsStore::ContextPath(dir), context.dump(2) + "\n");
  return {count, records.size()};
}

}  // namespace rummage
