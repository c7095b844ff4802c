// --trial / --video selections: "all", indices and inclusive ranges; every bad one is refused naming the flag.
#include "benchmark/runner/trial_selection.h"

#include <gtest/gtest.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(TrialSelectionTest, IndicesRangesAndAll) {
  const TrialSelection some = TrialSelection::Parse("0-3,17,9-9", 20, "--video");
  for (size_t t = 0; t < 20; ++t) EXPECT_EQ(some.Contains(t), t <= 3 || t == 9 || t == 17) << t;
  EXPECT_FALSE(some.empty());
  const TrialSelection all = TrialSelection::Parse("all", 5, "--video");
  EXPECT_TRUE(all.Contains(0));
  EXPECT_TRUE(all.Contains(1000));  // all: whatever the suite holds
  EXPECT_TRUE(TrialSelection().empty());
  EXPECT_FALSE(TrialSelection().Contains(0));
}

TEST(TrialSelectionTest, BadSelectionsAreRefusedNamingTheFlag) {
  testing::ExpectInputError([] { TrialSelection::Parse("", 10, "--video"); }, {"--video", "'' is not a trial"});
  testing::ExpectInputError([] { TrialSelection::Parse("1,,2", 10, "--video"); }, {"--video", "'' is not"});
  testing::ExpectInputError([] { TrialSelection::Parse("3-1", 10, "--trial"); }, {"--trial", "runs backwards"});
  testing::ExpectInputError([] { TrialSelection::Parse("-2", 10, "--video"); }, {"'-2' is not a trial"});
  testing::ExpectInputError([] { TrialSelection::Parse("x", 10, "--video"); }, {"'x' is not a trial"});
  testing::ExpectInputError([] { TrialSelection::Parse("10", 10, "--video"); },
                            {"trial 10 is beyond the suite (trials 0-9)"});
  testing::ExpectInputError([] { TrialSelection::Parse("0", 0, "--video"); }, {"beyond the suite (no trials)"});
  testing::ExpectInputError([] { TrialSelection::Parse("99999999999999999999", 10, "--video"); },
                            {"is not a trial index"});
  testing::ExpectInputError([] { TrialSelection::Parse(" 1", 10, "--video"); }, {"' 1' is not"});
}

}  // namespace
}  // namespace rummage
