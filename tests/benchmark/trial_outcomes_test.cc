// How trials ended, tallied: every status counted in its order, each status but found with its commonest reason,
// refusals summed by kind, and which statuses are the search's own.
#include "benchmark/runner/trial_outcomes.h"

#include <gtest/gtest.h>

#include <string>

namespace rummage {
namespace {

TrialRecord Ended(EpisodeStatus status, const std::string& detail, std::map<std::string, int> refusals = {}) {
  TrialRecord record;
  record.episode.status = status;
  record.episode.detail = detail;
  record.episode.refusals_by_kind = std::move(refusals);
  return record;
}

TEST(TrialOutcomesTest, CountsStatusesWithTheirCommonestReasons) {
  TrialOutcomes outcomes;
  EXPECT_EQ(outcomes.Text(), "no trials");
  for (int i = 0; i < 3; ++i) outcomes.Add(Ended(EpisodeStatus::kFound, "", {{"blocked", 1}}));
  outcomes.Add(Ended(EpisodeStatus::kPolicyFailure, "the policy threw: b"));
  outcomes.Add(Ended(EpisodeStatus::kPolicyFailure, "the policy threw: a", {{"not_seen", 20}}));
  outcomes.Add(Ended(EpisodeStatus::kPolicyFailure, "the policy threw: a"));
  outcomes.Add(Ended(EpisodeStatus::kGaveUp, ""));
  EXPECT_EQ(outcomes.trials(), 7u);
  EXPECT_EQ(outcomes.Count(EpisodeStatus::kPolicyFailure), 3);
  // found first (EpisodeStatus order), then gave_up, then policy_failure; a reason is the commonest one.
  EXPECT_EQ(outcomes.Text(), "3 found, 1 gave_up (no reason given), 3 policy_failure (the policy threw: a)");
  const nlohmann::json json = outcomes.ToJson();
  EXPECT_EQ(json["statuses"], (nlohmann::json{{"found", 3}, {"gave_up", 1}, {"policy_failure", 3}}));
  EXPECT_EQ(json["refusals"], (nlohmann::json{{"blocked", 3}, {"not_seen", 20}}));
  ASSERT_EQ(json["reasons"].size(), 3u);
  EXPECT_EQ(json["reasons"][1], (nlohmann::json{{"status", "policy_failure"}, {"reason", "the policy threw: a"}, {"trials", 2}}));
  EXPECT_EQ(json["reasons"][2]["reason"], "the policy threw: b");
  // Tallies add up.
  TrialOutcomes twice = outcomes;
  twice.Add(outcomes);
  EXPECT_EQ(twice.Count(EpisodeStatus::kFound), 6);
  EXPECT_EQ(twice.ToJson()["refusals"]["not_seen"], 40);
}

TEST(TrialOutcomesTest, ReasonsAreShortAndFewPerStatus) {
  TrialOutcomes outcomes;
  for (int i = 0; i < 5; ++i) outcomes.Add(Ended(EpisodeStatus::kBudget, "reason " + std::to_string(i)));
  outcomes.Add(Ended(EpisodeStatus::kPolicyFailure, std::string(1000, 'x')));
  const nlohmann::json json = outcomes.ToJson();
  ASSERT_EQ(json["reasons"].size(), static_cast<size_t>(TrialOutcomes::kReasonsShown) + 1);
  EXPECT_LE(json["reasons"].back()["reason"].get<std::string>().size(), 160u);
}

TEST(TrialOutcomesTest, OnlyFaultsOutsideTheSearchAreNotTheSearchsOwn) {
  for (const auto& [status, name] : kEpisodeStatusNames) {
    const bool search = status == EpisodeStatus::kFound || status == EpisodeStatus::kFalseDetection ||
                        status == EpisodeStatus::kGaveUp || status == EpisodeStatus::kBudget;
    EXPECT_EQ(EndedBySearch(status), search) << name;
  }
}

}  // namespace
}  // namespace rummage
