// The results directory of a suite run: context.json (suite, hash, machine, versions) and trials.jsonl (one line
// per completed trial, appended as each finishes). Reopening it resumes: completed trials are kept, a torn last
// line from a killed run is cut off, and a directory made by a different suite is refused.
#pragma once

#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "benchmark/runner/trial_record.h"

namespace rummage {

// trials.jsonl as resume and the report read it (one reader, one set of rules).
struct TrialRecordsFile {
  std::vector<TrialRecord> records;  // the complete lines' records, in file order
  std::vector<size_t> lines;         // each record's line number (from 1), for errors
  size_t complete_bytes = 0;         // where a torn last line starts (the file's size if there is none)
};
// Every complete line must be a trial record (of this schema, within the JSON nesting limit) with an index below
// trials_total, recorded once. A last line without its newline is a killed writer's: it is left out. A missing
// file has no records. Throws InputError(path, "line N...", ...).
TrialRecordsFile ReadTrialRecords(const std::string& path, size_t trials_total);

class ResultsStore {
 public:
  // Creates dir if needed, writes context.json on first use, or checks it against suite_hash. Throws InputError.
  ResultsStore(const std::string& dir, const nlohmann::json& context, const std::string& suite_hash);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  const std::set<size_t>& completed() const { return completed_; }
  // Appends one record as one write() of one line (a kill never leaves half a record behind but the last line,
  // which reopening cuts off); flushes to disk at most once a second and on Sync(). Thread-safe.
  void Append(const nlohmann::json& record);
  void Sync();

  static std::string TrialsPath(const std::string& dir) { return dir + "/trials.jsonl"; }
  static std::string ContextPath(const std::string& dir) { return dir + "/context.json"; }

 private:
  std::string dir_;
  int fd_ = -1;
  std::set<size_t> completed_;
  std::mutex mutex_;
  double last_sync_ = 0.0;
};

}  // namespace rummage
