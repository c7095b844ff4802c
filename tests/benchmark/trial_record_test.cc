// A trial record nobody filled in is not found and cannot be read back as a result.
#include "benchmark/runner/trial_record.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(TrialRecordTest, ARecordNobodyFilledInIsNotFoundAndCannotBeReadBack) {
  const TrialRecord record;
  EXPECT_EQ(record.episode.status, EpisodeStatus::kNotRun);
  EXPECT_FALSE(record.found());
  const nlohmann::json json = record.ToJson();
  EXPECT_EQ(json["status"], "not_run");
  EXPECT_EQ(json["found"], false);
  testing::ExpectInputError([&] { TrialRecord::FromJson(json, "trials.jsonl", "line 3"); },
                            {"trials.jsonl", "line 3.status", "never ran"});
}

TEST(TrialRecordTest, AFilledInRecordReadsBackAsWritten) {
  TrialRecord record;
  record.trial = 5;
  record.policy = "sim-geom";
  record.target = "cup";
  record.episode.status = EpisodeStatus::kFound;
  record.episode.removals = {{4, 2}, {7, 2}};
  record.removed_types = {"pot", "cereal"};
  record.episode.planning_ms = {1.5, 2.25};
  record.calibration_p = {0.25, 0.75};
  record.calibration_p_one = {0.1, 0.9};
  record.calibration_p_task = {0.4, 0.8};
  record.calibration_in = {0, 1};
  record.prior_containers = 12;
  record.learnt_containers = {{{"cup", 2}, {"glass", 1}}, {{"pot", 1}}};
  const TrialRecord back = TrialRecord::FromJson(record.ToJson(), "trials.jsonl", "line 1");
  EXPECT_EQ(back.ToJson(), record.ToJson());
  EXPECT_EQ(back.learnt_containers, record.learnt_containers);
  EXPECT_TRUE(back.found());
  EXPECT_EQ(back.items_moved(), 2);
  EXPECT_EQ(back.decisions(), 2);
  EXPECT_EQ(back.removed_types, record.removed_types);
  EXPECT_EQ(back.episode.removals[1].container, 2);
  EXPECT_EQ(back.episode.removals[1].object, -1);  // records name containers and types, not object ids
}

// The one list of keys both writes and reads: every key a record writes is required when it is read (but the two
// it only writes for people), and a derived key that disagrees with what it derives from is refused by name.
TEST(TrialRecordTest, EveryWrittenKeyIsReadBackOrCheckedAndNamedWhenMissing) {
  TrialRecord record;
  record.policy = "sim";
  record.episode.status = EpisodeStatus::kBudget;
  record.episode.removals = {{1, 0}};
  record.removed_types = {"cup"};
  record.episode.planning_ms = {3.0};
  const nlohmann::json json = record.ToJson();
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) {
    if (value.is_object() && key != "refusals_by_kind" && key != "physics_warnings") {
      for (const auto& [inner, unused] : value.items()) keys.push_back(key + "." + inner);
    } else {
      keys.push_back(key);
    }
  }
  EXPECT_EQ(keys.size(), 34u);  // a new key shows up here, and in docs/formats.md's table
  for (const std::string& key : keys) {
    nlohmann::json without = json;
    const size_t dot = key.find('.');
    if (dot == std::string::npos) {
      without.erase(key);
    } else {
      without[key.substr(0, dot)].erase(key.substr(dot + 1));
    }
    if (key == "containers_visited" || key == "timing.planning_ms_total") {
      EXPECT_NO_THROW(TrialRecord::FromJson(without, "trials.jsonl", "line 1")) << key;
    } else {
      testing::ExpectInputError([&] { TrialRecord::FromJson(without, "trials.jsonl", "line 1"); },
                                {"trials.jsonl", key == "schema_version" ? "without schema_version" : "line 1." + key});
    }
  }
  nlohmann::json wrong = json;
  wrong["decisions"] = 2;
  testing::ExpectInputError([&] { TrialRecord::FromJson(wrong, "trials.jsonl", "line 1"); },
                            {"line 1.decisions", "disagrees with timing.planning_ms"});
  wrong = json;
  wrong["items_moved"] = 0;
  testing::ExpectInputError([&] { TrialRecord::FromJson(wrong, "trials.jsonl", "line 1"); },
                            {"line 1.items_moved", "disagrees with removals"});
}

}  // namespace
}  // namespace rummage

namespace rummage {
namespace {

// The record schema's number is written once in the docs (the heading of formats.md's "Trial records"), and the plot
// script reads the same one (the README said 2 and formats.md 3 and 4 at once).
TEST(TrialRecordTest, TheDocsAndThePlotScriptStateTheSchemaNumberOnce) {
  const std::string formats = testing::ReadSourceFile("docs/formats.md");
  const std::string heading = "## Trial records (schema " + std::to_string(TrialRecord::kSchemaVersion) + ")";
  EXPECT_NE(formats.find(heading), std::string::npos) << heading;
  for (const char* stale : {"schema_version` 3", "record_schema_version` (3", "always 5", "always 4", "always 3"}) {
    EXPECT_EQ(formats.find(stale), std::string::npos) << stale;
  }
  const std::string readme = testing::ReadSourceFile("README.md");
  for (int v = 1; v <= TrialRecord::kSchemaVersion + 1; ++v) {
    EXPECT_EQ(readme.find("schema " + std::to_string(v)), std::string::npos) << "the README states schema " << v;
  }
  const std::string script = testing::ReadSourceFile("benchmark/plots/bench_report.py");
  EXPECT_NE(script.find("SCHEMA_VERSION = " + std::to_string(TrialRecord::kSchemaVersion) + "\n"), std::string::npos);
}

}  // namespace
}  // namespace rummage
