// The world interface's vocabulary: refusal kinds and cost models are each named once, as records spell them.
#include "env/world.h"

#include <gtest/gtest.h>

#include "env/cost_model.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(WorldVocabularyTest, RefusalsAndCostModelsAreNamedOnce) {
  testing::ExpectNamesEveryValue(kRefusalNames, Refusal::kArmCollision);
  testing::ExpectNamesEveryValue(kCostModelNames, CostModel::kVolume);
  EXPECT_STREQ(RefusalName(Refusal::kNotSeen), "not_seen");
  CostModel model = CostModel::kUnit;
  EXPECT_TRUE(ParseCostModel("volume", &model));
  EXPECT_EQ(model, CostModel::kVolume);
  for (const Refusal arm : kArmFailures) EXPECT_TRUE(IsArmFailure(arm)) << RefusalName(arm);
  EXPECT_FALSE(IsArmFailure(Refusal::kBlocked));
  EXPECT_FALSE(IsArmFailure(Refusal::kNone));
}

}  // namespace
}  // namespace rummage
