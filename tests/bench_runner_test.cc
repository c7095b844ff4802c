// The suite runner end to end through the rummage binary: thread-count independence, resuming after a kill,
// torn lines, refusing a different suite, and bad suite files (exit 2, nothing written).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::RunRummage;
using testing::SourcePath;
using testing::WriteTempFile;

std::string SuiteText(int trials, uint64_t seed = 7, const std::string& policies = "") {
  const std::string list = policies.empty()
      ? R"([{"name": "systematic"}, {"name": "sim-geom", "params": {"samples": 60}}, {"name": "oracle"}])"
      : policies;
  return R"({"name": "runner-test", "world": "shelf", "catalog": ")" + SourcePath("models/objects/catalog.json") +
         R"(", "generator": {"name": "kitchen", "containers": 10}, "policies": )" + list +
         R"(, "targets": [{"type": "cup", "label": "small"}, {"type": "pot", "label": "large"}], "trials": )" +
         std::to_string(trials) + R"(, "seed": )" + std::to_string(seed) + "}";
}

std::string Dir(const std::string& name) {
  return std::filesystem::path(WriteTempFile("anchor", "")).parent_path().string() + "/" + name;
}

// trial index -> record without wall-clock times.
std::map<size_t, nlohmann::json> Records(const std::string& dir) {
  std::map<size_t, nlohmann::json> records;
  std::ifstream in(dir + "/trials.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line);
    record.erase("timing");
    const size_t trial = record.at("trial").get<size_t>();
    EXPECT_FALSE(records.count(trial)) << "trial " << trial << " recorded twice";
    records[trial] = record;
  }
  return records;
}

size_t LineCount(const std::string& path) {
  std::ifstream in(path);
  return static_cast<size_t>(std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

TEST(BenchRunnerTest, SameResultsWhateverTheThreadCount) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(4));
  const std::string one = Dir("one"), two = Dir("two");
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + one + " --threads 1 --no-progress").exit_code, 0);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + two + " --threads 2 --no-progress").exit_code, 0);
  const auto a = Records(one), b = Records(two);
  EXPECT_EQ(a.size(), 4u * 2u * 3u);
  EXPECT_EQ(a, b);
}

TEST(BenchRunnerTest, ResumingAfterAKillGivesTheUninterruptedResults) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(30));
  const std::string reference = Dir("reference"), killed = Dir("killed");
  std::filesystem::remove_all(reference);
  std::filesystem::remove_all(killed);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + reference + " --no-progress").exit_code, 0);
  const size_t total = Records(reference).size();
  ASSERT_EQ(total, 30u * 2u * 3u);

  // Start a single-threaded run in the background and SIGKILL it once some trials are on disk.
  const std::string pid_file = Dir("pid");
  ASSERT_EQ(std::system((std::string(RUMMAGE_CLI_PATH) + " bench run " + suite + " -o " + killed +
                         " --threads 1 --no-progress >/dev/null 2>&1 & echo $! > " + pid_file).c_str()),
            0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (LineCount(killed + "/trials.jsonl") < 10 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::ifstream pid_in(pid_file);
  int pid = 0;
  pid_in >> pid;
  ASSERT_GT(pid, 0);
  std::system(("kill -9 " + std::to_string(pid) + " 2>/dev/null; sleep 0.2").c_str());
  const size_t before = Records(killed).size();
  EXPECT_LT(before, total) << "the run finished before it could be killed; the test proves less";
  // A torn record, as a kill in the middle of a write would leave.
  std::ofstream(killed + "/trials.jsonl", std::ios::app) << R"({"trial": 3, "policy": "sys)";

  const auto resumed = RunRummage("bench run " + suite + " -o " + killed + " --no-progress --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(resumed.out)["already_done"].get<size_t>(), before);
  EXPECT_EQ(Records(killed), Records(reference));
}

TEST(BenchRunnerTest, StopAfterThenResumeCompletesWithoutRepeats) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(3));
  const std::string dir = Dir("partial");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --stop-after 5 --no-progress").exit_code, 0);
  EXPECT_EQ(Records(dir).size(), 5u);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  EXPECT_EQ(Records(dir).size(), 18u);
  // Running a finished suite again changes nothing.
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  EXPECT_EQ(LineCount(dir + "/trials.jsonl"), 18u);
}

TEST(BenchRunnerTest, RefusesResultsOfADifferentSuite) {
  const std::string dir = Dir("other");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + WriteTempFile("a.json", SuiteText(1, 1)) + " -o " + dir + " --no-progress").exit_code, 0);
  const auto result = RunRummage("bench run " + WriteTempFile("b.json", SuiteText(1, 2)) + " -o " + dir + " --no-progress");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("different suite"), std::string::npos) << result.err;
  EXPECT_EQ(Records(dir).size(), 6u);
}

TEST(BenchRunnerTest, BadSuiteFilesWriteNothing) {
  struct Case {
    std::string text, fragment;
  };
  const std::vector<Case> cases = {
      {SuiteText(1, 1, R"([{"name": "telepathy"}])"), "unknown policy 'telepathy'"},
      {SuiteText(1, 1, R"([{"name": "sim", "params": {"samples": -3}}])"), "policies[0].params.samples"},
      {[] {
         std::string s = SuiteText(1);
         s.replace(s.find("\"pot\""), 5, "\"unicorn\"");
         return s;
       }(),
       "targets[1].type: unknown object type 'unicorn'"},
      {[] {
         std::string s = SuiteText(1);
         s.replace(s.find("\"trials\""), 8, "\"trails\"");
         return s;
       }(),
       "unknown field 'trails'"},
      {R"({"name": "x", "world": "shelf"})", "catalog: missing field"},
      {SuiteText(1, 1, R"([{"name": "sim", "parmas": {"samples": 50}}])"), "policies[0]: unknown field 'parmas'"},
      {SuiteText(1, 1, R"([{"name": "sim"}, {"name": "sim", "params": {"samples": 50}}])"), "share the label 'sim'"},
      {SuiteText(1, 1, R"([{"name": "sim"}, {"name": "sim", "label": "Sim 50", "params": {"samples": 5}}])"),
       "policies[1].params.samples"},
      {"{\"name\": ", "malformed JSON"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string suite = WriteTempFile("bad" + std::to_string(i) + ".json", cases[i].text);
    const std::string dir = Dir("never" + std::to_string(i));
    std::filesystem::remove_all(dir);
    const auto result = RunRummage("bench run " + suite + " -o " + dir);
    EXPECT_EQ(result.exit_code, 2) << cases[i].fragment;
    EXPECT_NE(result.err.find(suite), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(cases[i].fragment), std::string::npos) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir)) << "a bad suite must not create " << dir;
  }
}

TEST(BenchRunnerTest, ReportWritesTablesAndFigures) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(6));
  const std::string dir = Dir("report");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  const auto result = RunRummage("bench report " + dir + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(result.out);
  EXPECT_EQ(summary["trials"].get<int>(), 36);
  EXPECT_EQ(summary["rows"].size(), 6u);
  for (const char* file : {"report.md", "summary.json", "fig4_small.png", "fig4_small.svg", "fig4_large.png",
                           "fig5_footprint.png", "reliability.png", "calibration.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  const auto missing = RunRummage("bench report " + Dir("no-such-results"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("context.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace rummage
