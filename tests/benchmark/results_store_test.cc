// The results directory directly: a new one gets its context, reopening keeps complete records and cuts a torn
// last line, another suite's directory and a second writer are refused, and a bad line is named by number.
#include "benchmark/runner/results_store.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "benchmark/runner/trial_record.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

std::string FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("rummage-store-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

nlohmann::json Context(size_t total) { return {{"suite_hash", "abc"}, {"trials_total", total}}; }

nlohmann::json Record(size_t trial) {
  TrialRecord record;
  record.trial = trial;
  record.policy = "systematic";
  record.target = "cup";
  record.episode.status = EpisodeStatus::kGaveUp;
  return record.ToJson();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ResultsStoreTest, ANewDirectoryGetsItsContextAndAppendedRecordsResume) {
  const std::string dir = FreshDir("new");
  {
    ResultsStore store(dir, Context(4), "abc");
    EXPECT_TRUE(store.completed().empty());
    store.Append(Record(2));
    store.Append(Record(0));
    store.Sync();
  }
  EXPECT_EQ(nlohmann::json::parse(Read(ResultsStore::ContextPath(dir)))["suite_hash"], "abc");
  const ResultsStore again(dir, Context(4), "abc");
  EXPECT_EQ(again.completed(), (std::set<size_t>{0, 2}));
  const TrialRecordsFile file = ReadTrialRecords(ResultsStore::TrialsPath(dir), 4);
  ASSERT_EQ(file.records.size(), 2u);
  EXPECT_EQ(file.records[0].trial, 2u);
  EXPECT_EQ(file.lines, (std::vector<size_t>{1, 2}));
}

TEST(ResultsStoreTest, ATornLastLineIsCutOffOnReopening) {
  const std::string dir = FreshDir("torn");
  { ResultsStore(dir, Context(3), "abc").Append(Record(1)); }
  const std::string whole = Read(ResultsStore::TrialsPath(dir));
  std::ofstream(ResultsStore::TrialsPath(dir), std::ios::app) << Record(2).dump().substr(0, 40);  // killed mid-write
  const TrialRecordsFile file = ReadTrialRecords(ResultsStore::TrialsPath(dir), 3);
  EXPECT_EQ(file.records.size(), 1u);
  EXPECT_EQ(file.complete_bytes, whole.size());
  {
    const ResultsStore store(dir, Context(3), "abc");
    EXPECT_EQ(store.completed(), (std::set<size_t>{1}));
  }
  EXPECT_EQ(Read(ResultsStore::TrialsPath(dir)), whole);
}

TEST(ResultsStoreTest, AnotherSuitesDirectoryAndASecondWriterAreRefused) {
  const std::string dir = FreshDir("other");
  const ResultsStore store(dir, Context(2), "abc");
  testing::ExpectInputError([&] { ResultsStore(dir, Context(2), "def"); },
                            {"context.json", "suite_hash", "different suite"});
  testing::ExpectInputError([&] { ResultsStore(dir, Context(2), "abc"); }, {"trials.jsonl", "another `rummage bench run`"});
  const std::string orphan = FreshDir("orphan");
  std::filesystem::create_directories(orphan);
  std::ofstream(ResultsStore::TrialsPath(orphan)) << Record(0).dump() << "\n";
  testing::ExpectInputError([&] { ResultsStore(orphan, Context(2), "abc"); }, {"without a context.json"});
}

TEST(ResultsStoreTest, BadLinesAreNamedByNumber) {
  const std::string dir = FreshDir("bad");
  std::filesystem::create_directories(dir);
  const std::string path = ResultsStore::TrialsPath(dir);
  const auto write = [&](const std::string& text) { std::ofstream(path, std::ios::trunc) << text; };
  write(Record(0).dump() + "\n\nnot json\n");
  testing::ExpectInputError([&] { ReadTrialRecords(path, 5); }, {"line 3", "not a trial record"});
  write(Record(0).dump() + "\n" + Record(0).dump() + "\n");
  testing::ExpectInputError([&] { ReadTrialRecords(path, 5); }, {"line 2.trial", "recorded twice"});
  write(Record(7).dump() + "\n");
  testing::ExpectInputError([&] { ReadTrialRecords(path, 5); }, {"line 1.trial", "not in this suite (5 trials)"});
  nlohmann::json old = Record(1);
  old["schema_version"] = 3;
  write(old.dump() + "\n");
  testing::ExpectInputError([&] { ReadTrialRecords(path, 5); }, {"line 1.schema_version", "schema 3, this rummage reads 6"});
  EXPECT_TRUE(ReadTrialRecords(dir + "/absent.jsonl", 5).records.empty());  // a missing file has no records
}

}  // namespace
}  // namespace rummage
