// The results directory of a suite run: context.json (suite, hash, machine, versions) and trials.jsonl (one line
// per completed trial, appended as each finishes). Reopening it resumes: completed trials are kept, a torn last
// line from a killed run is cut off, and a directory made by a different suite is refused.
#pragma once

#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace rummage {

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
