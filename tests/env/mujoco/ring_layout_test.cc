// The ring layout (env/mujoco/scene_mjcf.h): up to four cupboards N, S, E, W around the robot, each in a frame
// turned by quarter turns. A turned cupboard must look, and be emptied, exactly as the same cupboard in a row.
#include <gtest/gtest.h>

#include <cmath>

#include "env/kitchen_domains.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/scene_mjcf.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenObjects;
using RingLayoutTest = testing::EglTest;

Domain FourCupboards(uint64_t index) {
  KitchenDomainOptions four;
  four.containers = 4;
  return KitchenDomainGenerator(KitchenCatalog(), four, "test").Generate(3, index, testing::KitchenType("cup"));
}

MujocoWorldOptions CounterPr2(SceneArrangement layout, RemovalStrategy removal = RemovalStrategy::kScripted) {
  MujocoWorldOptions options = testing::Pr2WorldOptions();
  options.floor_height = 1.0;
  options.layout = layout;
  options.removal = removal;
  return options;
}

// Maps there and back are the identity, directions keep their length, and boxes stay boxes of the same size.
TEST(ContainerFrameTest, QuarterTurnsMapPointsDirectionsAndBoxesBothWays) {
  Rng rng(5);
  for (int turns = 0; turns < 4; ++turns) {
    const ContainerFrame frame{Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()), turns};
    EXPECT_NEAR(frame.Rotation().determinant(), 1.0, 1e-15);
    EXPECT_TRUE(frame.Rotation().isApprox(
        Eigen::AngleAxisd(turns * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
    // +y of the frame is the heading a robot looking in faces.
    const Eigen::Vector3d inward = frame.DirectionToWorld(Eigen::Vector3d::UnitY());
    EXPECT_NEAR(std::atan2(inward.y(), inward.x()), std::remainder(frame.InwardHeading(), 2 * M_PI), 1e-12);
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d p(rng.Normal(), rng.Normal(), rng.Normal());
      EXPECT_LT((frame.ToLocal(frame.ToWorld(p)) - p).norm(), 1e-12);
      EXPECT_EQ(frame.DirectionToLocal(frame.DirectionToWorld(p)), p);
      EXPECT_EQ(frame.DirectionToWorld(p).norm(), p.norm());
      const Box3 box{{p.x(), p.y(), p.z()}, {p.x() + 0.1, p.y() + 0.2, p.z() + 0.3}};
      const Box3 world = frame.BoxToWorld(box), back = frame.BoxToLocal(world);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(back.min[a], box.min[a], 1e-12);
        EXPECT_NEAR(back.max[a], box.max[a], 1e-12);
      }
      EXPECT_NEAR(world.Volume(), box.Volume(), 1e-12);
    }
  }
}

// Every opening of the ring is ring_radius from the middle and faces it; the cupboards, the side table and the
// floor plan are apart; what a ring cannot be is refused by name.
TEST(ContainerFrameTest, TheRingPutsFourOpeningsAroundTheMiddleFacingIt) {
  const Domain domain = FourCupboards(0);
  LayoutOptions options;
  options.arrangement = SceneArrangement::kRing;
  options.ring_radius = 1.2;
  options.floor_height = 1.0;
  const SceneLayout layout = LayoutScene(domain, options);
  ASSERT_EQ(layout.frames.size(), 4u);
  const Eigen::Vector3d expected_inward[4] = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}};  // N, S, E, W
  for (size_t c = 0; c < 4; ++c) {
    const ContainerFrame& frame = layout.frames[c];
    const auto& in = domain.containers[c].interior;
    const Eigen::Vector3d middle = frame.ToWorld({in[0] / 2, 0.0, 0.0});
    EXPECT_NEAR(std::hypot(middle.x(), middle.y()), 1.2, 1e-12) << c;
    EXPECT_EQ(frame.DirectionToWorld(Eigen::Vector3d::UnitY()), expected_inward[c]) << c;
    EXPECT_EQ(frame.origin.z(), 1.0);
  }
  Domain five = domain;
  five.containers.push_back(domain.containers[0]);
  testing::ExpectInputError([&] { LayoutScene(five, options); }, {"layout", "at most 4"});
  LayoutOptions units = options;
  units.shelves_per_unit = 2;
  testing::ExpectInputError([&] { LayoutScene(domain, units); }, {"shelves_per_unit"});
  LayoutOptions tight = options;
  tight.ring_radius = 0.25;  // narrower than the cupboards are wide
  testing::ExpectInputError([&] { LayoutScene(domain, tight); }, {"stand_off", "overlap"});
  MujocoWorldOptions world_options = CounterPr2(SceneArrangement::kRing);
  world_options.shelves_per_unit = 3;
  const std::optional<OptionProblem> problem = world_options.Problem();
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->key, "shelves_per_unit");
}

// The robot looks into each cupboard of the ring from the middle, turning only, and sees what it sees of the same
// cupboard in a row: the same objects at the same boxes, and the same depth returns inside the interior (in the
// container's frame), so the belief is the same whichever way the cupboard faces.
TEST_F(RingLayoutTest, EachRingCupboardLooksAsTheSameCupboardInARow) {
  const Domain domain = FourCupboards(1);
  MujocoWorld row(domain, KitchenCatalog(), KitchenObjects(), CounterPr2(SceneArrangement::kRow));
  MujocoWorld ring(domain, KitchenCatalog(), KitchenObjects(), CounterPr2(SceneArrangement::kRing));
  row.Reset(2);
  ring.Reset(2);
  const mjModel* m = ring.model();
  const int base_x = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "base_x")];
  const int base_y = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "base_y")];
  for (int c = 0; c < 4; ++c) {
    const StepResult a = row.Step(Action::Look(c)), b = ring.Step(Action::Look(c));
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_NEAR(ring.data()->qpos[base_x], 0.0, 1e-9) << "looks are from the middle of the ring";
    EXPECT_NEAR(ring.data()->qpos[base_y], 0.0, 1e-9);
    ASSERT_EQ(testing::SeenIds(a.observation), testing::SeenIds(b.observation)) << "container " << c;
    EXPECT_GT(a.observation.objects.size(), 0u);
    for (size_t k = 0; k < a.observation.objects.size(); ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(a.observation.objects[k].box.min[axis], b.observation.objects[k].box.min[axis], 1e-9);
        EXPECT_NEAR(a.observation.objects[k].box.max[axis], b.observation.objects[k].box.max[axis], 1e-9);
      }
    }
    const PointCloudSighting &ca = a.observation.clouds.at(0), &cb = b.observation.clouds.at(0);
    EXPECT_LT((ca.origin - cb.origin).norm(), 1e-6) << "the camera stands where it stands in front of a row";
    const Box3 interior = domain.containers[static_cast<size_t>(c)].InteriorBox();
    const auto inside = [&](const PointCloudSighting& cloud, Eigen::Vector3d* mean) {
      int n = 0;
      *mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& p : cloud.points) {
        if (!interior.Contains(Box3{{p.x(), p.y(), p.z()}, {p.x(), p.y(), p.z()}}, 1e-3)) continue;
        *mean += p;
        ++n;
      }
      if (n > 0) *mean /= n;
      return n;
    };
    Eigen::Vector3d ma, mb;
    const int na = inside(ca, &ma), nb = inside(cb, &mb);
    EXPECT_GT(na, 500) << "container " << c;
    EXPECT_NEAR(nb, na, 0.01 * na) << "container " << c;
    EXPECT_LT((ma - mb).norm(), 0.002) << "container " << c;
  }
  // Turning from one cupboard to the next costs nothing in a scripted world, but the ring's looks are all from
  // the middle: only a turn apart.
  EXPECT_EQ(ring.ActionCost(Action::Look(1)), 0.0);
}

// Scripted removals slide each object straight out of its turned opening and onto the side table; the space it
// took is reported free in its container's frame, and its neighbours stay put.
TEST_F(RingLayoutTest, ScriptedRemovalsSlideOutOfEveryTurnedOpening) {
  const Domain domain = FourCupboards(2);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), CounterPr2(SceneArrangement::kRing));
  world.Reset(4);
  for (int c = 0; c < 4; ++c) ASSERT_TRUE(world.Step(Action::Look(c)).ok);
  int removed = 0;
  for (int c = 0; c < 4; ++c) {
    const std::vector<int> removable = world.RemovableObjects(c);
    ASSERT_FALSE(removable.empty()) << "container " << c;
    const int o = removable.front();
    const StepResult r = world.Step(Action::Remove(o));
    ASSERT_TRUE(r.ok) << r.info.refusal_text;
    EXPECT_LT(r.info.disturbance_m, 0.01) << "container " << c;
    ASSERT_EQ(r.observation.free_space.size(), 1u);
    const Box3& freed = r.observation.free_space[0].box;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(freed.min[a], domain.objects[static_cast<size_t>(o)].box.min[a], 0.005);
    const mjData* d = world.data();
    const int q = world.model()->jnt_qposadr[world.model()->body_jntadr[mj_name2id(
        world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())]];
    const Eigen::Vector3d slot = SideTableSlot(removed++);
    EXPECT_NEAR(d->qpos[q], slot.x(), 0.02) << "on its side-table slot";
    EXPECT_NEAR(d->qpos[q + 1], slot.y(), 0.02);
    EXPECT_GT(d->qpos[q + 2], kTableHeight);
  }
}

// The PR2's arm takes a front object out of each of the four cupboards, whichever way it faces, and puts it on the
// side table; the executed seconds are what ActionCost said, and a look costs the base's turn.
TEST_F(RingLayoutTest, TheArmTakesAnObjectOutOfEachTurnedCupboard) {
  const Domain domain = FourCupboards(2);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(),
                    CounterPr2(SceneArrangement::kRing, RemovalStrategy::kPr2Arm));
  world.Reset(4);
  ASSERT_TRUE(world.Step(Action::Look(0)).ok);
  // From N (heading +y) to S (heading -y): half a turn at kBaseTurnSpeed, no drive; the head turns meanwhile.
  const double to_south = world.ActionCost(Action::Look(1));
  EXPECT_GE(to_south, M_PI / kBaseTurnSpeed - 1e-9);
  EXPECT_LT(to_south, M_PI / kBaseTurnSpeed + 2.0);
  for (int c = 1; c < 4; ++c) ASSERT_TRUE(world.Step(Action::Look(c)).ok);
  int taken = 0;
  for (int c = 0; c < 4; ++c) {
    // The removable object nearest the opening.
    int o = -1;
    for (int k : world.RemovableObjects(c)) {
      if (o < 0 || domain.objects[static_cast<size_t>(k)].box.min[1] < domain.objects[static_cast<size_t>(o)].box.min[1]) o = k;
    }
    ASSERT_GE(o, 0) << "container " << c;
    const double estimate = world.ActionCost(Action::Remove(o));
    ASSERT_TRUE(std::isfinite(estimate)) << "container " << c << " object " << o << ": " << world.ArmPlan(o).why;
    const StepResult r = world.Step(Action::Remove(o));
    ASSERT_TRUE(r.ok) << "container " << c << ": " << r.info.refusal_text;
    EXPECT_NEAR(r.cost, estimate, 1e-9);
    EXPECT_LT(r.info.disturbance_m, 0.02);
    EXPECT_TRUE(world.IsRemoved(o));
    ++taken;
  }
  EXPECT_EQ(taken, 4) << "a front object out of each of N, S, E and W";
}

}  // namespace
}  // namespace rummage
