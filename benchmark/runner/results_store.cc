#include "benchmark/runner/results_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

TrialRecordsFile ReadTrialRecords(const std::string& path, size_t trials_total) {
  TrialRecordsFile file;
  std::string text;
  if (std::ifstream in{path, std::ios::binary}) {
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  } else if (std::error_code error; std::filesystem::exists(path, error) || error) {
    throw InputError(path, "", "cannot read the trial records");
  }
  const size_t last_newline = text.rfind('\n');
  file.complete_bytes = last_newline == std::string::npos ? 0 : last_newline + 1;
  std::set<size_t> seen;
  std::stringstream lines(text.substr(0, file.complete_bytes));
  std::string line;
  size_t line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_number);
    nlohmann::json json;
    try {
      json = ParseJsonText(line, path);  // with the nesting limit
    } catch (const InputError&) {
      throw InputError(path, where, "not a trial record");
    }
    TrialRecord record = TrialRecord::FromJson(json, path, where);
    if (record.trial >= trials_total) {
      throw InputError(path, where + ".trial",
                       "trial " + std::to_string(record.trial) + " is not in this suite (" + std::to_string(trials_total) +
                           " trials)");
    }
    if (!seen.insert(record.trial).second) {
      throw InputError(path, where + ".trial", "trial " + std::to_string(record.trial) + " is recorded twice");
    }
    file.records.push_back(std::move(record));
    file.lines.push_back(line_number);
  }
  return file;
}

ResultsStore::ResultsStore(const std::string& dir, const nlohmann::json& context, const std::string& suite_hash)
    : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create results directory: " + ec.message());
  const std::string context_path = ContextPath(dir);
  if (std::filesystem::exists(context_path)) {
    const nlohmann::json existing = ReadJsonFile(context_path);
    const std::string hash = existing.value("suite_hash", "");
    if (hash != suite_hash) {
      throw InputError(context_path, "suite_hash",
                       "these results come from a different suite or catalog (" + hash + ", now " + suite_hash +
                           "); use another output directory");
    }
  } else {
    // Records without their context cannot be told apart from another suite's: never adopt them.
    if (std::filesystem::exists(TrialsPath(dir))) {
      throw InputError(TrialsPath(dir), "", "trial records without a context.json beside them; use another output directory");
    }
    WriteFileAtomically(context_path, context.dump(2) + "\n");
  }
  const std::string trials_path = TrialsPath(dir);
  const TrialRecordsFile existing = ReadTrialRecords(trials_path, JsonField(context, "context")["trials_total"].AsNonNegativeInt());
  for (const TrialRecord& record : existing.records) completed_.insert(record.trial);
  fd_ = ::open(trials_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(trials_path, "", std::string("cannot open for appending: ") + std::strerror(errno));
  // One writer per results directory: a second run would append duplicates.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(trials_path, "", "another `rummage bench run` is writing these results");
  }
  // Keep every complete line; cut a torn last line (a run killed mid-write).
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  if (size > static_cast<off_t>(existing.complete_bytes) &&
      ::ftruncate(fd_, static_cast<off_t>(existing.complete_bytes)) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw InputError(trials_path, "", "cannot cut off the torn last line: " + reason);
  }
  last_sync_ = Now();
}

ResultsStore::~ResultsStore() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void ResultsStore::Append(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "no space written";
      if (before >= 0) ::ftruncate(fd_, before);  // never leave half a record in the middle of the file
      throw InputError(TrialsPath(dir_), "", "cannot append: " + reason);
    }
    written += static_cast<size_t>(n);
  }
  completed_.insert(record.at("trial").get<size_t>());
  if (Now() - last_sync_ > 1.0) {
    ::fdatasync(fd_);
    last_sync_ = Now();
  }
}

void ResultsStore::Sync() {
  std::lock_guard<std::mutex> lock(mutex_);
  ::fdatasync(fd_);
  last_sync_ = Now();
}

}  // namespace rummage
