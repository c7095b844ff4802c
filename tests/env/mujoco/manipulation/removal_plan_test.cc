// What nobody planned never reads as planned (as OMPL's PlannerStatus starts as UNKNOWN), and the MuJoCo world's
// enums are named once.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/scene_mjcf.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(RemovalPlanTest, APlanNobodyMadeIsNotPlanned) {
  const RemovalPlan plan;
  EXPECT_EQ(plan.status, RemovalPlanStatus::kNotPlanned);
  EXPECT_FALSE(plan.ok());
}

TEST(RemovalPlanTest, PlanningWithNoArmGivesNoPlan) {
  const MjModelPtr model = LoadMjcfString(
      "<mujoco><worldbody><body name='b'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>", "inline");
  ASSERT_NE(model, nullptr);
  const MjDataPtr data(mj_makeData(model.get()));
  double seconds = -1.0;
  const RemovalPlan plan = PlanRemovalWithFirstArm({}, data.get(), 1, Box3{}, ContainerFrame{}, {0.5, 0.4, 0.3}, 1,
                                                   &seconds);
  EXPECT_FALSE(plan.ok());
  EXPECT_EQ(plan.status, RemovalPlanStatus::kNotPlanned);
  EXPECT_EQ(plan.why, "no arm to plan with");
  EXPECT_EQ(seconds, 0.0);
}

TEST(RemovalPlanTest, TheMujocoWorldsEnumsAreNamedOnce) {
  testing::ExpectNamesEveryValue(kSceneArrangementNames, SceneArrangement::kRing);
  testing::ExpectNamesEveryValue(kRemovalStrategyNames, RemovalStrategy::kPr2Arm);
  EXPECT_STREQ(RemovalStrategyName(RemovalStrategy::kPr2Arm), "pr2-arm");
}

}  // namespace
}  // namespace rummage
