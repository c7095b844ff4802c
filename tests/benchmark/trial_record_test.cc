// A trial record nobody filled in is not found and cannot be read back as a result.
#include "benchmark/runner/trial_record.h"

#include <gtest/gtest.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(TrialRecordTest, ARecordNobodyFilledInIsNotFoundAndCannotBeReadBack) {
  const TrialRecord record;
  EXPECT_EQ(record.status, EpisodeStatus::kNotRun);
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
  record.status = EpisodeStatus::kFound;
  record.removals = {{2, "pot"}, {2, "cereal"}};
  record.calibration_p = {0.25, 0.75};
  record.calibration_in = {0, 1};
  const TrialRecord back = TrialRecord::FromJson(record.ToJson(), "trials.jsonl", "line 1");
  EXPECT_EQ(back.ToJson(), record.ToJson());
  EXPECT_TRUE(back.found());
  EXPECT_EQ(back.items_moved(), 2);
}

}  // namespace
}  // namespace rummage
