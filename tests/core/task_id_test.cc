#include "core/task_id.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rummage {
namespace {

TEST(TaskIdTest, ParsesNamespaceNameAndVersion) {
  const std::optional<TaskId> id = ParseTaskId("rummage/paper-fig4-v12");
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(id->name, "rummage/paper-fig4");
  EXPECT_EQ(id->version, 12);
  EXPECT_EQ(id->ToString(), "rummage/paper-fig4-v12");
}

TEST(TaskIdTest, RefusesAnythingElse) {
  for (const std::string& bad : std::vector<std::string>{"", "paper-fig4-v1", "rummage/paper-fig4", "rummage/paper-fig4-v", "rummage/paper-fig4-v0",
                                "rummage/paper-fig4-v01", "rummage/Paper-v1", "rummage/paper fig4-v1", "/paper-v1",
                                "rummage/-v1", "rummage/a/b-v1", "rummage/paper-v1x", "rummage/paper-v9999999",
                                std::string(200, 'a') + "/b-v1"}) {
    EXPECT_FALSE(ParseTaskId(bad).has_value()) << bad;
  }
}

TEST(TaskIdTest, ClosestIdsAreNearestFirstAndOnlyNearOnes) {
  const std::vector<std::string> known = {"rummage/paper-fig4-v1", "rummage/paper-fig4-ci-v1", "rummage/mujoco-pr2-v1"};
  const std::vector<std::string> closest = ClosestIds("rummage/paper-fg4-v1", known);
  ASSERT_FALSE(closest.empty());
  EXPECT_EQ(closest[0], "rummage/paper-fig4-v1");
  EXPECT_TRUE(ClosestIds("completely-unrelated-words", known).empty());
  EXPECT_LE(ClosestIds("rummage/x-v1", known).size(), 3u);
  EXPECT_EQ(ClosestIds(std::string(100000, 'r'), known).size(), 0u);  // bounded work on huge input
}

}  // namespace
}  // namespace rummage
