// The suite runner end to end through the rummage binary: thread-count independence, resuming after a kill,
// torn lines, refusing a different suite, and bad suite files (exit 2, nothing written).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include "benchmark/runner/shards.h"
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

// A one-trial suite with the first occurrence of `from` replaced by `to`.
std::string Edited(const std::string& from, const std::string& to) {
  std::string s = SuiteText(1);
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(BenchRunnerTest, BadSuiteFilesWriteNothing) {
  struct Case {
    std::string text, fragment;
  };
  const std::vector<Case> cases = {
      {SuiteText(1, 1, R"([{"name": "telepathy"}])"), "unknown policy 'telepathy'"},
      {SuiteText(1, 1, R"([{"name": "sim", "params": {"samples": -3}}])"), "policies[0].params.samples"},
      {Edited("\"pot\"", "\"unicorn\""),
       "targets[1].type: unknown object type 'unicorn'"},
      {Edited("\"trials\"", "\"trails\""),
       "unknown field 'trails'"},
      {R"({"name": "x", "world": "shelf"})", "catalog: missing field"},
      {SuiteText(1, 1, R"([{"name": "sim", "parmas": {"samples": 50}}])"), "policies[0]: unknown field 'parmas'"},
      {SuiteText(1, 1, R"([{"name": "sim"}, {"name": "sim", "params": {"samples": 50}}])"), "share the label 'sim'"},
      {SuiteText(1, 1, R"([{"name": "sim"}, {"name": "sim", "label": "Sim 50", "params": {"samples": 5}}])"),
       "policies[1].params.samples"},
      {"{\"name\": ", "malformed JSON"},
      {Edited("\"trials\"", "\"mujoco\": {\"width\": 64}, \"trials\""),
       "mujoco: options for world 'mujoco', but the suite's world is 'shelf', which does not honour them"},
      {Edited("\"world\": \"shelf\"", "\"world\": \"mujoco\", \"mujoco\": {\"width\": 8}"),
       "mujoco.width: width must be in [16, 1920] pixels"},
      {Edited("\"world\": \"shelf\"", "\"world\": \"holodeck\""),
       "world: unknown world 'holodeck' (known: shelf, mujoco)"},
      {Edited("\"trials\"", "\"shelf\": {\"look_cost\": -1}, \"trials\""),
       "shelf.look_cost: look_cost must be in [0, 1000]"},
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
  for (const auto& row : summary["rows"]) {  // the median inside its bootstrap interval
    EXPECT_LE(row["median_ci95"][0].get<double>(), row["median"].get<double>()) << row.dump();
    EXPECT_GE(row["median_ci95"][1].get<double>(), row["median"].get<double>()) << row.dump();
  }
  ASSERT_EQ(summary["comparisons"].size(), 6u);  // 3 pairs of policies per target
  for (const auto& c : summary["comparisons"]) {
    EXPECT_EQ(c["domains"].get<int>(), 6);
    EXPECT_LE(c["a_fewer"].get<double>() + c["b_fewer"].get<double>(), 1.0);
  }
  // Mean items moved, regret to the oracle and the pairs' mean differences, recomputed from the records.
  std::map<std::pair<std::string, std::string>, std::map<int, double>> moved;  // (target, policy) -> domain -> items
  for (const auto& [trial, record] : Records(dir)) {
    ASSERT_TRUE(record["found"].get<bool>()) << record.dump();  // the shelf world finds every target
    moved[{record["target"], record["policy_label"]}][record["domain"].get<int>()] = record["items_moved"].get<double>();
    // P(the one target is in c) sums to 1 over the containers at each decision of a policy with a model.
    const auto& p_one = record["calibration"]["p_one"];
    ASSERT_EQ(p_one.size(), record["calibration"]["p"].size());
    for (size_t d = 0; d + 10 <= p_one.size(); d += 10) {
      double sum = 0;
      for (size_t c = d; c < d + 10; ++c) sum += p_one[c].get<double>();
      EXPECT_NEAR(sum, 1.0, 1e-3) << "trial " << trial << " decision " << d / 10;
    }
  }
  const auto mean_of = [](const std::map<int, double>& a, const std::map<int, double>* b) {
    double sum = 0;
    for (const auto& [domain, items] : a) sum += items - (b ? b->at(domain) : 0.0);
    return sum / static_cast<double>(a.size());
  };
  for (const auto& row : summary["rows"]) {
    const auto& mine = moved.at({row["target"], row["policy_label"]});
    const auto& oracle = moved.at({row["target"], "oracle"});
    EXPECT_NEAR(row["mean"].get<double>(), mean_of(mine, nullptr), 1e-9) << row.dump();
    EXPECT_EQ(row["regret_to"], "oracle");
    EXPECT_NEAR(row["regret"].get<double>(), mean_of(mine, &oracle), 1e-9) << row.dump();
    EXPECT_EQ(row["regret_domains"].get<int>(), 6);
    for (const char* interval : {"mean", "regret"}) {
      const auto& ci = row[std::string(interval) + "_ci95"];
      EXPECT_LE(ci[0].get<double>(), row[interval].get<double>() + 1e-12) << row.dump();
      EXPECT_GE(ci[1].get<double>(), row[interval].get<double>() - 1e-12) << row.dump();
    }
    const bool model = row["policy"] == "sim-geom";  // systematic and the oracle record no beliefs
    for (const char* key : {"ece", "brier", "ece_one", "brier_one"}) {
      EXPECT_EQ(row[key].is_number(), model) << key << " " << row.dump();
    }
  }
  for (const auto& c : summary["comparisons"]) {
    const auto& a = moved.at({c["target"], c["a"]});
    EXPECT_NEAR(c["mean_difference"].get<double>(), mean_of(a, &moved.at({c["target"], c["b"]})), 1e-9) << c.dump();
    EXPECT_EQ(c["verdict_by"], "mean_difference");
    const double low = c["mean_difference_ci95"][0], high = c["mean_difference_ci95"][1];
    EXPECT_EQ(c["verdict"], high < 0 ? c["a"].get<std::string>() + " fewer"
                            : low > 0 ? c["b"].get<std::string>() + " fewer"
                                      : std::string("not separated")) << c.dump();
  }
  for (const char* file : {"report.md", "summary.json", "fig4_small.png", "fig4_small.svg", "fig4_large.png",
                           "fig5_footprint.png", "reliability.png", "reliability_one.png", "calibration.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  // A suite without the "paper-fig4" tag gets no comparison with the paper's numbers.
  std::ifstream report(dir + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("Paper (Wong"), std::string::npos);
  EXPECT_NE(text.find("## Orderings"), std::string::npos);
  EXPECT_NE(text.find("## Calibration"), std::string::npos);
  EXPECT_NE(text.find("| regret to oracle |"), std::string::npos);
  EXPECT_EQ(text.find("## Robot seconds"), std::string::npos) << "the shelf world's robot does not move";
  EXPECT_FALSE(summary["rows"][0].contains("seconds_median"));
  EXPECT_FALSE(summary["comparisons"][0].contains("seconds"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/seconds_small.png"));
  const auto missing = RunRummage("bench report " + Dir("no-such-results"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("context.json"), std::string::npos) << missing.err;
}

// Labels are optional in suites: the report, its figures and the plot script name targets and policies by type
// and policy name then. The paper's tag brings the paper's numbers into the report.
TEST(BenchRunnerTest, ASuiteWithoutLabelsReportsAndPlots) {
  std::string text = R"({"name": "no-labels", "tags": ["paper-fig4"], "catalog": ")" +
                     SourcePath("models/objects/catalog.json") +
                     R"(", "generator": {"name": "kitchen", "containers": 4}, "policies": [{"name": "systematic"},
      {"name": "sim", "params": {"samples": 40}}], "targets": [{"type": "cup"}, {"type": "pot"}], "trials": 3, "seed": 4})";
  const std::string suite = WriteTempFile("no-labels.json", text);
  const std::string dir = Dir("no-labels");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  const auto result = RunRummage("bench report " + dir + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(result.out);
  EXPECT_EQ(summary["rows"].size(), 4u);
  EXPECT_EQ(summary["rows"][0]["target_label"], "cup");
  EXPECT_EQ(summary["rows"][0]["policy_label"], "systematic");
  for (const char* file : {"fig4_cup.png", "fig4_pot.png", "fig5_footprint.png", "reliability.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  // The paper's tag brings the paper's numbers only to the paper's setting: this copy has 4 containers, not 10.
  std::ifstream report(dir + "/report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_EQ(md.find("Paper (Wong"), std::string::npos);
  EXPECT_NE(md.find("The suite is tagged paper-fig4, but its generator.containers is 4, not 10, so the paper's numbers "
                    "are not shown."),
            std::string::npos)
      << md;
}

// Costs that are not items get their own table, with intervals: the volume cost model here.
TEST(BenchRunnerTest, CostsThatAreNotItemsGetColumns) {
  const std::string text = R"({"name": "volume", "catalog": ")" + SourcePath("models/objects/catalog.json") +
                           R"(", "generator": {"name": "kitchen", "containers": 3}, "cost_model": "volume",
      "policies": [{"name": "systematic"}, {"name": "expected-cost"}], "targets": [{"type": "cup"}], "trials": 4, "seed": 4})";
  const std::string suite = WriteTempFile("volume.json", text);
  const std::string dir = Dir("volume");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  ASSERT_EQ(RunRummage("bench report " + dir + " --no-plots").exit_code, 0);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  EXPECT_FALSE(summary["cost_is_items"].get<bool>());
  std::ifstream report(dir + "/report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  ASSERT_NE(md.find("## Costs"), std::string::npos) << md;
  for (const auto& row : summary["rows"]) {
    const double mean = row["mean_cost"].get<double>();
    EXPECT_LE(row["mean_cost_ci95"][0].get<double>(), mean);
    EXPECT_GE(row["mean_cost_ci95"][1].get<double>(), mean);
    EXPECT_NE(md.find(fmt::format("| {} | {:.2f} | {:.2f}–{:.2f} |", row["policy_label"].get<std::string>(), mean,
                                  row["mean_cost_ci95"][0].get<double>(), row["mean_cost_ci95"][1].get<double>())),
              std::string::npos)
        << md;
  }
}

// Runs the suite into a new dir and returns the first line of its trials.jsonl ("" if the run failed).
std::string RunAndReadFirstRecord(const std::string& suite, const std::string& dir) {
  std::filesystem::remove_all(dir);
  const auto run = RunRummage("bench run " + suite + " -o " + dir + " --no-progress");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(dir + "/trials.jsonl");
  std::string first;
  std::getline(in, first);
  return first;
}

// The report's robot-motion table counts the arm's refusals by attempt and by object: a record whose robot moved,
// with 3 refused attempts at 1 object never taken out, next to 2 removals, gives 2/5 and 2/3.
TEST(BenchRunnerTest, TheRobotMotionTableCountsRefusalsByAttemptAndByObject) {
  const std::string suite = WriteTempFile("motion.json", SuiteText(1, 7, R"([{"name": "systematic"}])"));
  const std::string dir = Dir("motion");
  const std::string first = RunAndReadFirstRecord(suite, dir);
  ASSERT_FALSE(first.empty());
  nlohmann::json record = nlohmann::json::parse(first);
  record["motion_s"] = 100.0;
  record["removals"] = nlohmann::json::array({{{"container", 0}, {"type", "cup"}}, {{"container", 0}, {"type", "cup"}}});
  record["items_moved"] = 2;
  record["refusals"] = 3;
  record["refusals_by_kind"] = {{"no_ik", 2}, {"no_path", 1}};
  record["arm_refused_objects"] = 1;
  std::ofstream(dir + "/trials.jsonl", std::ios::trunc) << record.dump() << "\n";
  const auto report = RunRummage("bench report " + dir + " --no-plots --json");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  ASSERT_EQ(summary.at("rows").size(), 1u);
  const nlohmann::json& row = summary.at("rows")[0];
  EXPECT_DOUBLE_EQ(row.at("removal_success").get<double>(), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(row.at("object_success").get<double>(), 2.0 / 3.0);
  EXPECT_EQ(row.at("arm_refused_objects").get<int>(), 1);
  std::ifstream md_file(dir + "/report.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("| 2 | 3 | 40.0% | 1 | 66.7% | no_ik 2, no_path 1 |"), std::string::npos) << md;
}

// With a robot that moves, the report leads with the seconds it took to find the target: median, 90th percentile and
// mean with their intervals, the regret in seconds, and the pairs ordered by seconds as well as by items. Here
// Systematic moves more items than the oracle but is given fewer seconds on every domain, so the two orderings
// disagree; one of its pot trials never finds the target, which makes its pot seconds "never".
TEST(BenchRunnerTest, TheRobotsSecondsLeadTheReportOfAMovingRobot) {
  const std::string suite =
      WriteTempFile("seconds.json", SuiteText(5, 7, R"([{"name": "systematic"}, {"name": "oracle"}])"));
  const std::string dir = Dir("seconds");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --no-progress").exit_code, 0);
  std::map<std::pair<std::string, std::string>, std::map<int, double>> seconds;  // (target, policy) -> domain -> s
  std::string rewritten, line;
  std::ifstream in(dir + "/trials.jsonl");
  while (std::getline(in, line)) {
    nlohmann::json record = nlohmann::json::parse(line);
    const int domain = record["domain"].get<int>();
    const bool systematic = record["policy"] == "systematic";
    record["motion_s"] = systematic ? 10.0 + 3.0 * domain : 60.0 + domain;
    if (systematic && record["target"] == "pot" && domain == 2) record["status"] = "gave_up";
    const bool found = record["status"] == "found";
    record["found"] = found;
    seconds[{record["target"], record["policy_label"]}][domain] =
        found ? record["motion_s"].get<double>() : std::numeric_limits<double>::infinity();
    rewritten += record.dump() + "\n";
  }
  in.close();
  std::ofstream(dir + "/trials.jsonl", std::ios::trunc) << rewritten;
  const auto console = RunRummage("bench report " + dir);
  ASSERT_EQ(console.exit_code, 0) << console.err;
  EXPECT_NE(console.out.find("median s  regret s"), std::string::npos) << console.out;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  for (const auto& row : summary.at("rows")) {
    const auto& mine = seconds.at({row["target"], row["policy_label"]});
    const auto& oracle = seconds.at({row["target"], "oracle"});
    std::vector<double> sorted;
    double sum = 0, regret = 0;
    for (const auto& [domain, s] : mine) {
      sorted.push_back(s);
      sum += s;
      regret += s - oracle.at(domain);
    }
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted.size(), 5u);
    const bool never = !std::isfinite(sum);
    EXPECT_EQ(row["seconds_median"].get<double>(), sorted[2]) << row.dump();
    if (never) {  // the 90th percentile falls on the trial that never found the target
      EXPECT_TRUE(row["seconds_p90"].is_null()) << row.dump();
      EXPECT_TRUE(row["seconds_mean"].is_null()) << row.dump();
      EXPECT_TRUE(row["seconds_regret"].is_null()) << row.dump();
      continue;
    }
    EXPECT_NEAR(row["seconds_p90"].get<double>(), sorted[3] + 0.6 * (sorted[4] - sorted[3]), 1e-9) << row.dump();
    EXPECT_NEAR(row["seconds_mean"].get<double>(), sum / 5.0, 1e-9) << row.dump();
    EXPECT_NEAR(row["seconds_regret"].get<double>(), regret / 5.0, 1e-9) << row.dump();
    for (const char* key : {"seconds_median", "seconds_p90", "seconds_mean", "seconds_regret"}) {
      const auto& ci = row[std::string(key) + "_ci95"];
      EXPECT_LE(ci[0].get<double>(), row[key].get<double>() + 1e-12) << key << " " << row.dump();
      EXPECT_GE(ci[1].get<double>(), row[key].get<double>() - 1e-12) << key << " " << row.dump();
    }
  }
  ASSERT_EQ(summary.at("comparisons").size(), 2u);
  for (const auto& c : summary.at("comparisons")) {
    ASSERT_TRUE(c.contains("seconds")) << c.dump();
    const auto& by_seconds = c["seconds"];
    EXPECT_EQ(by_seconds["domains"].get<int>(), 5);
    if (c["target"] == "cup") {  // Systematic is given 10-22 s against the oracle's 60-64 s on every domain
      EXPECT_EQ(by_seconds["a_fewer"].get<double>(), 1.0) << c.dump();
      EXPECT_EQ(by_seconds["verdict_by"], "mean_difference");
      EXPECT_EQ(by_seconds["verdict"], "systematic sooner") << c.dump();
      EXPECT_LT(by_seconds["mean_difference"].get<double>(), -38.0) << c.dump();
      EXPECT_NE(c["verdict"], "systematic fewer") << "the items moved still order them as they were";
    } else {  // pot: a never on one domain, so the verdict goes by the shares
      EXPECT_EQ(by_seconds["verdict_by"], "margin") << c.dump();
      EXPECT_TRUE(by_seconds["mean_difference"].is_null()) << c.dump();
    }
  }
  std::ifstream md_file(dir + "/report.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  const size_t lead = md.find("## Robot seconds to find the target"), items = md.find("## Items moved");
  ASSERT_NE(lead, std::string::npos) << md;
  ASSERT_NE(items, std::string::npos) << md;
  EXPECT_LT(lead, items) << "the seconds lead";
  EXPECT_NE(md.find("## Orderings by robot seconds"), std::string::npos) << md;
  EXPECT_NE(md.find("| systematic sooner |"), std::string::npos) << md;
  for (const char* file : {"seconds_small.png", "seconds_large.png", "fig4_small.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
}

// Records are read through one schema: a record of another schema version, a record twice, or records without
// their context.json are refused, by resume and report alike, with one line naming the file and line.
TEST(BenchRunnerTest, RecordsOfAnotherSchemaDuplicatesAndOrphansAreRefused) {
  const std::string suite = WriteTempFile("schema.json", SuiteText(1, 3));
  const std::string dir = Dir("schema");
  const std::string first = RunAndReadFirstRecord(suite, dir);
  ASSERT_FALSE(first.empty());
  const auto rewrite = [&](const std::string& text) {
    std::ofstream out(dir + "/trials.jsonl", std::ios::trunc);
    out << text;
  };
  nlohmann::json old = nlohmann::json::parse(first);
  old["schema_version"] = 1;
  rewrite(old.dump() + "\n");
  for (const std::string& command : {"bench run " + suite + " -o " + dir + " --no-progress", "bench report " + dir}) {
    const auto result = RunRummage(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find("trials.jsonl: line 1.schema_version: trial record schema 1"), std::string::npos)
        << result.err;
  }
  rewrite(first + "\n" + first + "\n");
  for (const std::string& command : {"bench run " + suite + " -o " + dir + " --no-progress", "bench report " + dir}) {
    const auto result = RunRummage(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find("recorded twice"), std::string::npos) << result.err;
  }
  nlohmann::json overcounted = nlohmann::json::parse(first);
  overcounted["arm_refused_objects"] = overcounted["refusals"].get<int>() + 1;
  rewrite(overcounted.dump() + "\n");
  for (const std::string& command : {"bench run " + suite + " -o " + dir + " --no-progress", "bench report " + dir}) {
    const auto result = RunRummage(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find("trials.jsonl: line 1.arm_refused_objects: more objects refused than refusals"),
              std::string::npos)
        << result.err;
  }
  // Resume and the report read trial records through one reader: the same rules for both.
  nlohmann::json foreign = nlohmann::json::parse(first);
  foreign["trial"] = 999;
  rewrite(first + "\n" + foreign.dump() + "\n");
  for (const std::string& command : {"bench run " + suite + " -o " + dir + " --no-progress", "bench report " + dir}) {
    const auto result = RunRummage(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find("trials.jsonl: line 2.trial: trial 999 is not in this suite"), std::string::npos)
        << result.err;
  }
  rewrite(first + "\n{\"broken\n" + first + "\n");
  for (const std::string& command : {"bench run " + suite + " -o " + dir + " --no-progress", "bench report " + dir}) {
    const auto result = RunRummage(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find("trials.jsonl: line 2: not a trial record"), std::string::npos) << result.err;
  }
  rewrite(first + "\n" + first.substr(0, first.size() / 2));  // a torn last line: both leave it out
  const auto report = RunRummage("bench report " + dir + " --no-plots --json");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_EQ(nlohmann::json::parse(report.out).at("trials"), 1);
  const auto resumed = RunRummage("bench run " + suite + " -o " + dir + " --no-progress --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(resumed.out).at("already_done"), 1);
  std::filesystem::remove(dir + "/context.json");
  rewrite(first + "\n");
  const auto orphan = RunRummage("bench run " + suite + " -o " + dir + " --no-progress");
  EXPECT_EQ(orphan.exit_code, 2);
  EXPECT_NE(orphan.err.find("without a context.json"), std::string::npos) << orphan.err;
}

TEST(ShardTest, ShardsAreWholeGroupsDisjointAndCoverEveryTrial) {
  for (const size_t policies : {1u, 3u, 6u}) {
    const size_t groups = 8, trials = groups * policies;  // e.g. 4 domains x 2 targets
    for (const int count : {1, 2, 3, 7, 8, 50}) {
      std::vector<int> owner(trials, -1);
      for (int k = 0; k < count; ++k) {
        const ShardSpec shard{k, count};
        for (size_t t = 0; t < trials; ++t) {
          if (!shard.Holds(t, policies)) continue;
          EXPECT_EQ(owner[t], -1) << "trial " << t << " in two shards of " << count;
          owner[t] = k;
        }
      }
      for (size_t t = 0; t < trials; ++t) {
        EXPECT_GE(owner[t], 0) << "trial " << t << " in no shard of " << count;
        EXPECT_EQ(owner[t], owner[t - t % policies]) << "a (domain, target) group split across shards";
      }
    }
  }
  EXPECT_EQ((ShardSpec{2, 5}.Dir("out")), "out/shard-2-of-5");
  EXPECT_EQ(ShardSpec{}.Dir("out"), "out/shard-0-of-1");  // one shard is still a shard: merge and status work
  for (const char* bad : {"3", "3/3", "-1/2", "a/b", "1/0", "0/10001", "1/2/3", ""}) {
    testing::ExpectInputError([&] { ShardSpec::Parse(bad, "--shard"); }, {"--shard"});
  }
  EXPECT_EQ(ShardSpec::Parse("3/16", "--shard").index, 3);
}

TEST(ShardTest, MergedShardsEqualTheSingleMachineRun) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(4));  // 8 groups of 3 trials
  const std::string whole = Dir("whole"), sharded = Dir("sharded"), many = Dir("many");
  for (const std::string& d : {whole, sharded, many}) std::filesystem::remove_all(d);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + whole + " --no-progress").exit_code, 0);
  for (int k = 0; k < 3; ++k) {
    const auto run = RunRummage("bench run " + suite + " -o " + sharded + " --shard " + std::to_string(k) +
                                "/3 --threads 1 --no-progress --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(nlohmann::json::parse(run.out).at("total"), k < 2 ? 9 : 6);  // groups 0,3,6 / 1,4,7 / 2,5
  }
  const auto status = RunRummage("bench status " + sharded + " --json");
  ASSERT_EQ(status.exit_code, 0) << status.err;
  for (const auto& shard : nlohmann::json::parse(status.out)) EXPECT_EQ(shard.at("state"), "complete");
  const auto merged = RunRummage("bench merge " + sharded + " --json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(nlohmann::json::parse(merged.out).at("trials"), 24);
  EXPECT_EQ(Records(sharded), Records(whole));
  EXPECT_EQ(RunRummage("bench report " + sharded + " --no-plots").exit_code, 0);
  // More shards than groups: the last ones hold nothing and still count as complete.
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(RunRummage("bench run " + suite + " -o " + many + " --shard " + std::to_string(k) + "/10 --no-progress")
                  .exit_code,
              0);
  }
  ASSERT_EQ(RunRummage("bench merge " + many).exit_code, 0);
  EXPECT_EQ(Records(many), Records(whole));
}

TEST(ShardTest, MergeRefusesMissingShardsOtherSuitesAndMisplacedRecords) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(2)), other = WriteTempFile("other.json", SuiteText(2, 8));
  const std::string dir = Dir("shards");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --shard 0/3 --no-progress").exit_code, 0);
  const auto status = RunRummage("bench status " + dir + " --json");
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const nlohmann::json shards = nlohmann::json::parse(status.out);
  ASSERT_EQ(shards.size(), 3u);
  EXPECT_EQ(shards[0].at("state"), "complete");
  EXPECT_EQ(shards[1].at("state"), "missing");
  ExpectCleanError(RunRummage("bench merge " + dir), {dir, "shards missing: 1, 2"});
  ASSERT_EQ(RunRummage("bench run " + other + " -o " + dir + " --shard 1/3 --no-progress").exit_code, 0);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --shard 2/3 --no-progress").exit_code, 0);
  ExpectCleanError(RunRummage("bench merge " + dir), {"shard-1-of-3/context.json", "suite_hash", "another suite"});
  std::filesystem::remove_all(dir + "/shard-1-of-3");
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --shard 1/3 --no-progress").exit_code, 0);
  ASSERT_EQ(RunRummage("bench merge " + dir).exit_code, 0);
  const auto lines = [&](int k) {
    std::ifstream in(dir + "/shard-" + std::to_string(k) + "-of-3/trials.jsonl");
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const auto write = [&](int k, const std::vector<std::string>& text) {
    std::ofstream out(dir + "/shard-" + std::to_string(k) + "-of-3/trials.jsonl", std::ios::trunc);
    for (const std::string& line : text) out << line << "\n";
  };
  const std::vector<std::string> zero = lines(0), one = lines(1);
  write(1, {one[0], zero[0]});  // a record in the wrong shard
  ExpectCleanError(RunRummage("bench merge " + dir), {"shard-1-of-3/trials.jsonl", "line 2.trial", "does not belong to shard 1"});
  write(1, {one[0]});  // trials missing
  ExpectCleanError(RunRummage("bench merge " + dir), {dir, "have not run yet", "(shard 1)"});
  write(1, {one[0], one[0]});  // recorded twice
  ExpectCleanError(RunRummage("bench merge " + dir), {"shard-1-of-3/trials.jsonl", "recorded twice"});
}

TEST(SlurmTest, TheJobArrayHoldsTheShardsLeftAndItsTasksCompleteTheRun) {
  const std::string suite = WriteTempFile("suite.json", SuiteText(2));  // 4 groups
  const std::string whole = Dir("whole"), dir = Dir("slurm-run"), bin = Dir("bin");
  for (const std::string& d : {whole, dir, bin}) std::filesystem::remove_all(d);
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + whole + " --no-progress").exit_code, 0);
  const auto dry = RunRummage("bench slurm " + suite + " -o " + dir + " --shards 3 --cpus-per-task 2 --max-running 2 "
                              "--partition short --time 00:10:00 --dry-run");
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  for (const std::string& line : {std::string("#SBATCH --array=0-2%2"), std::string("#SBATCH --cpus-per-task=2"),
                                  std::string("#SBATCH --partition=short"), std::string("#SBATCH --time=00:10:00"),
                                  std::string("--shard \"${SLURM_ARRAY_TASK_ID}/3\""), std::string("'" + suite + "'")}) {
    EXPECT_NE(dry.out.find(line), std::string::npos) << line << " in\n" << dry.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir)) << "a dry run writes nothing";
  // Shards 0 and 2 ran elsewhere: only shard 1 is submitted, through sbatch (a stand-in that records its call).
  for (const char* shard : {"0/3", "2/3"}) {
    ASSERT_EQ(RunRummage("bench run " + suite + " -o " + dir + " --shard " + shard + " --no-progress").exit_code, 0);
  }
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/sbatch") << "#!/bin/sh\necho \"$@\" > \"$(dirname \"$0\")/args\"\necho 4242\n";
  std::filesystem::permissions(bin + "/sbatch", std::filesystem::perms::owner_all);
  const std::string path = getenv("PATH");
  setenv("PATH", (bin + ":" + path).c_str(), 1);
  const auto submitted = RunRummage("bench slurm " + suite + " -o " + dir + " --shards 3");
  setenv("PATH", path.c_str(), 1);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  EXPECT_NE(submitted.out.find("submitted job 4242 (1 of 3 shards"), std::string::npos) << submitted.out;
  std::ifstream args_in(bin + "/args");
  const std::string args((std::istreambuf_iterator<char>(args_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(args, "--parsable " + dir + "/slurm/array.sbatch\n");
  std::ifstream script_in(dir + "/slurm/array.sbatch");
  const std::string script((std::istreambuf_iterator<char>(script_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("#SBATCH --array=1\n"), std::string::npos) << script;
  // The array task, as Slurm would start it.
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=2 bash " + dir + "/slurm/array.sbatch >/dev/null 2>&1").c_str()), 0);
  const auto done = RunRummage("bench slurm " + suite + " -o " + dir + " --shards 3");
  ASSERT_EQ(done.exit_code, 0) << done.err;
  EXPECT_NE(done.out.find("all 3 shards are complete"), std::string::npos) << done.out;
  ASSERT_EQ(RunRummage("bench merge " + dir).exit_code, 0);
  EXPECT_EQ(Records(dir), Records(whole));
  // Bad requests: one line each, nothing submitted.
  ExpectCleanError(RunRummage("bench slurm " + suite + " -o " + dir + " --shards 4"), {dir, "3-way split"});
  ExpectCleanError(RunRummage("bench run " + suite + " -o " + dir + " --shard 0/4"), {dir, "3-way split"});
  ExpectCleanError(RunRummage("bench slurm " + suite + " -o " + Dir("x") + " --shards 0"), {"--shards"});
  ExpectCleanError(RunRummage("bench slurm " + suite + " -o " + Dir("x") + " --shards 2 --partition 'a b'"), {"--partition"});
  ExpectCleanError(RunRummage("bench slurm " + suite + " -o " + Dir("x") + " --shards 2 --time '1;2'"), {"--time"});
  // Regression: a 100 000-letter partition overflowed std::regex's recursion (a segfault); now a bounded word.
  ExpectCleanError(RunRummage("bench slurm " + suite + " -o " + Dir("x") + " --shards 2 --dry-run --partition " +
                              std::string(100000, 'p')),
                   {"--partition", "at most 256 characters"});
  setenv("PATH", "/nonexistent", 1);
  const auto missing = RunRummage("bench slurm " + suite + " -o " + Dir("y") + " --shards 2");
  setenv("PATH", path.c_str(), 1);
  ExpectCleanError(missing, {"sbatch", "not found"});
}

}  // namespace
}  // namespace rummage
