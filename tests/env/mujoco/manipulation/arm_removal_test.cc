// The PR2's arm removals: collision checking against the live scene, IK, planning a removal, and executing it in
// the MuJoCo world.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "core/random.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/urdf_to_mjcf.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenObjects;
const auto Type = testing::KitchenType;
using ArmRemovalTest = testing::EglTest;

MujocoWorldOptions Pr2Options() { return testing::Pr2WorldOptions(); }

ArmOptions Arm() {
  ArmOptions options;
  options.urdf = testing::SourcePath("models/robots/pr2/pr2.urdf");
  return options;
}

// The PR2's right arm standing in front of a generated domain's cupboards, facing them as for a removal, its
// collision checker showing the world: where the IK tests solve.
struct StandingArm {
  Domain domain = KitchenDomainGenerator(KitchenCatalog(), KitchenDomainOptions{}, "test").Generate(0, 4, Type("cup"));
  MujocoWorld world{domain, KitchenCatalog(), KitchenObjects(), Pr2Options()};
  ArmManipulator arm{world.model(), Arm()};
  const mjModel* m = arm.checker().model();
  mjData* d = arm.checker().data();
  StandingArm() {
    arm.checker().SyncScene(world.data());
    arm.SetStand(d, {0.5, -0.5, M_PI / 2, 0.2});
  }
};

// Over random cupboards and objects, some against a side wall: every grasp is a proper rotation pointing into the
// cupboard with its pregrasp 8 cm back along the tool; face grasps press on the front face, finger tips on it and
// the palm clear of the side walls where the face allows; the palm stays off the floor and top boards; the palm on
// edge is offered for every object, straddles only for objects narrower than the open fingers.
TEST(SideGraspsTest, GraspsPressOnTheFaceClearOfTheWallsAndBoards) {
  Rng rng(77);
  const double finger_gap = 0.08;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d in(0.3 + 0.4 * rng.Uniform(), 0.2 + 0.2 * rng.Uniform(), 0.14 + 0.26 * rng.Uniform());
    const double w = 0.04 + 0.16 * rng.Uniform(), dep = 0.04 + 0.1 * rng.Uniform(), h = 0.06 + 0.07 * rng.Uniform();
    const int where = trial % 3;  // against the left wall, the right wall, or anywhere
    const double x0 = where == 0 ? 0.0 : where == 1 ? in.x() - w : rng.Uniform() * (in.x() - w);
    const double y0 = rng.Uniform() * (in.y() - dep);
    const Box3 object{{x0, y0, 0.0}, {x0 + w, y0 + dep, h}};
    const std::vector<Grasp> grasps = SideGrasps(object, Eigen::Vector3d::Zero(), in, finger_gap);
    int straddles = 0, on_edge = 0;
    for (const Grasp& g : grasps) {
      const Eigen::Matrix3d& r = g.grasp.rotation;
      ASSERT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-9);
      ASSERT_NEAR(r.determinant(), 1.0, 1e-9);
      EXPECT_GT(r.col(0).y(), 0.75);  // into the cupboard: at most 0.6 rad down and 0.25 rad aside
      EXPECT_LT((g.pregrasp.position - (g.grasp.position - kApproachDistance * r.col(0))).norm(), 1e-12);
      EXPECT_EQ(g.pregrasp.rotation, r);
      const bool rolled = std::abs(r.col(2).z()) < 0.5;  // the fingers open up and down: the palm on edge
      const double across = 0.5 * (rolled ? kPalmThickness : kPalmWidth), up = 0.5 * (rolled ? kPalmWidth : kPalmThickness);
      const Eigen::Vector3d& p = g.grasp.position;
      if (in.z() >= 2 * up + 0.01) {
        EXPECT_GE(p.z(), up + 0.005 - 1e-12);
        EXPECT_LE(p.z(), in.z() - up - 0.005 + 1e-12);
      }
      if (g.straddle) {
        ++straddles;
        EXPECT_FALSE(rolled);
        EXPECT_NEAR(p.x(), 0.5 * (object.min[0] + object.max[0]), 1e-12);
        EXPECT_GT(g.opening, 0.5 * w);
        continue;
      }
      on_edge += rolled ? 1 : 0;
      EXPECT_EQ(g.opening, 0.0);
      EXPECT_NEAR(p.y(), object.min[1] + 0.003, 1e-12);
      const double tips = rolled ? 0.015 : 0.005;
      EXPECT_GE(p.x(), object.min[0] + tips - 1e-12);
      EXPECT_LE(p.x(), object.max[0] - tips + 1e-12);
      // Clear of the walls wherever some point of the face is.
      const double lo = std::max(object.min[0] + tips, across + 0.006), hi = std::min(object.max[0] - tips, in.x() - across - 0.006);
      if (lo <= hi) {
        EXPECT_GE(p.x(), lo - 1e-12) << "trial " << trial;
        EXPECT_LE(p.x(), hi + 1e-12) << "trial " << trial;
      }
    }
    EXPECT_GT(on_edge, 0);
    EXPECT_EQ(straddles > 0, w < finger_gap - 0.01);
  }
  // A spice jar flush with the left wall: the palm on edge clears the wall, pressing right of the jar's middle.
  const Box3 jar{{0.0, 0.2, 0.0}, {0.05, 0.25, 0.09}};
  bool clear = false;
  for (const Grasp& g : SideGrasps(jar, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.48, 0.34, 0.30), finger_gap)) {
    if (std::abs(g.grasp.rotation.col(2).z()) < 0.5) clear = clear || g.grasp.position.x() >= 0.5 * kPalmThickness + 0.006 - 1e-12;
  }
  EXPECT_TRUE(clear);
}

// Poses of random configurations are reached from other seeds; a pose out of the arm's reach is reported as not
// reached, with the error of the best try.
TEST_F(ArmRemovalTest, IkReachesReachablePosesAndReportsUnreachableOnes) {
  StandingArm standing;
  ArmManipulator& arm = standing.arm;
  const mjModel* m = standing.m;
  mjData* d = standing.d;
  Rng rng(3);
  const ArmChain& chain = arm.arm().chain;
  int reached = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd truth(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const ArmJoint& j = chain.joints[static_cast<size_t>(i)];
      truth[i] = j.lower + (0.1 + 0.8 * rng.Uniform()) * (j.upper - j.lower);
    }
    arm.arm().Set(d, truth);
    mj_kinematics(m, d);
    const ToolPose goal = ToolPoseIn(d, arm.arm());
    Eigen::VectorXd seed(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) seed[i] = truth[i] + 0.5 * (2 * rng.Uniform() - 1);
    const IkResult ik = SolveIk(m, d, arm.arm(), goal, {seed, arm.home()});
    if (!ik.ok) continue;
    ++reached;
    EXPECT_TRUE(chain.WithinLimits(ik.q));
    arm.arm().Set(d, ik.q);
    mj_kinematics(m, d);
    const ToolPose got = ToolPoseIn(d, arm.arm());
    EXPECT_LT((got.position - goal.position).norm(), 1e-3);
    EXPECT_LT(Eigen::AngleAxisd(got.rotation * goal.rotation.transpose()).angle(), 0.01);
  }
  EXPECT_GE(reached, 36);
  ToolPose far;
  far.position = Eigen::Vector3d(0.0, 3.0, 1.0);
  const IkResult no = SolveIk(m, d, arm.arm(), far, {arm.home()});
  EXPECT_FALSE(no.ok);
  EXPECT_GT(no.position_error, 1.0);
}

// A solution refused by accept slides through the arm's null space: the tool stays on its pose while the raised body
// (the elbow) goes up, until accept takes it; without the slide the same refusal is final.
TEST_F(ArmRemovalTest, IkSlidesARefusedSolutionUpThroughTheNullSpace) {
  StandingArm standing;
  ArmManipulator& arm = standing.arm;
  const mjModel* m = standing.m;
  mjData* d = standing.d;
  const int elbow = mj_name2id(m, mjOBJ_BODY, "r_elbow_flex_link");
  ASSERT_GE(elbow, 0);
  Eigen::VectorXd forward(7);
  forward << 0.0, 0.2, 0.0, -1.2, 0.0, -0.6, 0.0;
  arm.arm().Set(d, forward);
  mj_kinematics(m, d);
  const ToolPose goal = ToolPoseIn(d, arm.arm());
  const IkResult plain = SolveIk(m, d, arm.arm(), goal, {forward});
  ASSERT_TRUE(plain.ok);
  const double elbow_at = d->xpos[3 * elbow + 2];
  // Refuse any solution whose elbow is not 3 cm higher than the plain one's.
  const auto higher = [&](const Eigen::VectorXd& q) {
    arm.arm().Set(d, q);
    mj_kinematics(m, d);
    return d->xpos[3 * elbow + 2] > elbow_at + 0.03;
  };
  EXPECT_FALSE(SolveIk(m, d, arm.arm(), goal, {forward}, {}, higher).ok);
  IkSettings slide;
  slide.raise_body = elbow;
  slide.slide_iterations = 40;
  const IkResult raised = SolveIk(m, d, arm.arm(), goal, {forward}, slide, higher);
  ASSERT_TRUE(raised.ok);
  EXPECT_EQ(raised.refused, 1);
  EXPECT_TRUE(arm.arm().chain.WithinLimits(raised.q));
  arm.arm().Set(d, raised.q);
  mj_kinematics(m, d);
  const ToolPose got = ToolPoseIn(d, arm.arm());
  EXPECT_LT((got.position - goal.position).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(got.rotation * goal.rotation.transpose()).angle(), 0.01);
  EXPECT_GT(d->xpos[3 * elbow + 2], elbow_at + 0.03);
}

// The cupboards at counter height, where the PR2's arm reaches in level above the floor board.
MujocoWorldOptions CounterPr2Options() {
  MujocoWorldOptions options = Pr2Options();
  options.floor_height = 1.0;
  return options;
}

// The right arm's collision checker in a generated domain's counter-height cupboards, showing the world.
struct CounterArm {
  Domain domain = KitchenDomainGenerator(KitchenCatalog(), KitchenDomainOptions{}, "test").Generate(0, 4, Type("cup"));
  MujocoWorld world{domain, KitchenCatalog(), KitchenObjects(), CounterPr2Options()};
  ArmManipulator arm{world.model(), Arm()};
  ArmCollisionChecker& checker = arm.checker();
  const mjModel* m = checker.model();
  mjData* d = checker.data();
  const Eigen::Vector3d origin = world.ContainerOrigin(0);
  CounterArm() { checker.SyncScene(world.data()); }
};

TEST_F(ArmRemovalTest, TheCheckerSeesTheArmInTheCupboardAndMovesTheHeldObjectWithTheTool) {
  CounterArm scene;
  auto& [domain, world, arm, checker, m, d, origin] = scene;
  const double torso = 1.0 + 0.12 - 0.79;
  // In front of cupboard 0, the tucked arm is free; the arm straight ahead at the floor board's height goes through
  // the cupboard's front.
  arm.SetStand(d, {origin.x() + 0.1, origin.y() - 0.45, M_PI / 2, torso});
  EXPECT_TRUE(checker.Valid(arm.home())) << checker.last_contact();
  Eigen::VectorXd ahead = Eigen::VectorXd::Zero(7);
  arm.SetStand(d, {origin.x() + 0.1, origin.y() - 0.45, M_PI / 2, 1.0 - 0.79});
  EXPECT_FALSE(checker.Valid(ahead));
  EXPECT_NE(checker.last_contact().find("r_"), std::string::npos) << checker.last_contact();  // an arm link
  // Held, an object keeps its pose relative to the tool.
  const int body = mj_name2id(m, mjOBJ_BODY, "object_0");
  arm.SetStand(d, {origin.x() + 0.1, origin.y() - 2.0, M_PI / 2, torso});
  arm.arm().Set(d, ahead);
  mj_kinematics(m, d);
  const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) - ToolPoseIn(d, arm.arm()).position;
  checker.Expect({.held = body});
  Eigen::VectorXd turned = ahead;
  turned[0] = -0.5;  // shoulder pan
  checker.Valid(turned);
  const ToolPose tool = ToolPoseIn(d, arm.arm());
  const Eigen::Vector3d now = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) - tool.position;
  EXPECT_NEAR(now.norm(), offset.norm(), 1e-9);
  EXPECT_GT((now - offset).norm(), 0.1);  // it turned with the tool
  checker.Expect({});
  EXPECT_EQ(checker.contacts().held, -1);
}

// Focus leaves out only what the arm cannot touch: over random arm configurations and finger openings at a stand in
// front of cupboard 0, no arm geom (clearance included) gets farther from the shoulder than reach(), and every check, empty-handed
// and holding an object with the base backed up, agrees with a check of the whole scene; the other cupboards'
// objects and the side table are left out, none of cupboard 0's.
TEST_F(ArmRemovalTest, FocusLeavesOutOnlyWhatTheArmCannotReach) {
  CounterArm scene;
  auto& [domain, world, arm, checker, m, d, origin] = scene;
  const StandPose stand{origin.x() + 0.1, origin.y() - 0.45, M_PI / 2, 1.0 + 0.12 - 0.79};
  arm.SetStand(d, stand);
  checker.Focus(0.0);
  EXPECT_GT(checker.focused_out(), 0);
  EXPECT_LT(checker.reach(), 1.6);  // a bound, but not a useless one (the PR2's arm is about 1 m long)
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    for (size_t o = 0; o < domain.objects.size(); ++o) {
      if (body != mj_name2id(m, mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())) continue;
      if (domain.objects[o].container == 0) {
        EXPECT_TRUE(m->geom_contype[g] || m->geom_conaffinity[g]) << "object " << o;
      }
    }
  }
  const ArmChain& chain = arm.arm().chain;
  Rng rng(7);
  const auto random_q = [&] {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const ArmJoint& j = chain.joints[static_cast<size_t>(i)];
      q[i] = j.lower + rng.Uniform() * (j.upper - j.lower);
    }
    return q;
  };
  std::vector<uint8_t> moving(static_cast<size_t>(m->nbody), 0);
  for (int b : arm.arm().shoulder_bodies) moving[static_cast<size_t>(b)] = 1;
  for (int b : arm.arm().distal_bodies) moving[static_cast<size_t>(b)] = 1;
  double farthest = 0.0;
  int valid = 0;
  for (int k = 0; k < 1500; ++k) {
    const Eigen::VectorXd q = random_q();
    // The fingers anywhere in their travel (they slide out from the gripper's middle).
    for (const int finger : arm.arm().finger_qpos) d->qpos[finger] = rng.Uniform() * arm.arm().finger_open;
    const bool focused = checker.Valid(q);
    const Eigen::Vector3d shoulder(d->xpos + 3 * arm.arm().shoulder_bodies.front());
    for (int g = 0; g < m->ngeom; ++g) {
      if (!moving[static_cast<size_t>(m->geom_bodyid[g])]) continue;
      farthest = std::max(farthest, (Eigen::Vector3d(d->geom_xpos + 3 * g) - shoulder).norm() + m->geom_rbound[g] +
                                        m->geom_margin[g]);
    }
    checker.Focus(INFINITY);
    ASSERT_EQ(checker.Valid(q), focused) << "configuration " << k << ": " << checker.last_contact();
    valid += focused;
    checker.Focus(0.0);
  }
  EXPECT_LE(farthest, checker.reach());
  EXPECT_GT(valid, 100);  // both kinds of answer were compared
  EXPECT_LT(valid, 1400);
  // Holding cupboard 0's first object, the base backed up 0.3 m: focused by the object's diagonal and the retreat.
  const int body = mj_name2id(m, mjOBJ_BODY, "object_0");
  const Box3& box = domain.objects[0].box;
  const double held_size = std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = random_q();
    const auto check = [&](double beyond) {
      checker.SyncScene(world.data());
      arm.SetStand(d, stand);
      checker.Focus(beyond);
      // The object in the hand: its centre half its depth ahead of the finger tips.
      arm.arm().Set(d, q);
      mj_kinematics(m, d);
      const ToolPose tool = ToolPoseIn(d, arm.arm());
      const int qpos = m->jnt_qposadr[m->body_jntadr[body]];
      Eigen::Map<Eigen::Vector3d>(d->qpos + qpos) = tool.position + 0.5 * (box.max[1] - box.min[1]) * tool.rotation.col(0);
      mj_kinematics(m, d);
      checker.Expect({.held = body});
      arm.SetStand(d, stand.Moved({0.0, -1.0}, 0.3));
      const bool ok = checker.Valid(q);
      checker.Expect({});
      return ok;
    };
    ASSERT_EQ(check(0.3 + held_size), check(INFINITY)) << "held, configuration " << k;
  }
}

// Plans for every object that is free in front (nothing before it) in one domain's cupboards: most are planned,
// every planned path is collision-free when replayed ten times as finely by a checker without clearance, and the
// same seed gives the same plan.
TEST_F(ArmRemovalTest, PlannedRemovalsReplayCollisionFreeAndRepeatBySeed) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(1, 4, Type("cup"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), CounterPr2Options());
  ArmManipulator arm(world.model(), Arm());
  ArmOptions exact = Arm();
  exact.clearance = 0.0;
  ArmManipulator replay(world.model(), exact);
  const std::vector<bool> seen(domain.objects.size(), true), removed(domain.objects.size(), false);
  int planned = 0, front = 0;
  for (int c = 0; c < 4; ++c) {
    for (int o : domain.RemovableObjects(c, seen, removed)) {
      const Box3& box = domain.objects[static_cast<size_t>(o)].box;  // the cupboard's frame
      if (box.min[1] > 0.12) continue;  // the front rows
      ++front;
      const int body = mj_name2id(world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str());
      const RemovalPlan plan = arm.PlanRemoval(world.data(), body, box, world.container_frame(c), domain.containers[static_cast<size_t>(c)].interior, 5);
      if (!plan.ok()) {
        EXPECT_TRUE(plan.status == RemovalPlanStatus::kNoIk || plan.status == RemovalPlanStatus::kNoPath);
        EXPECT_FALSE(plan.why.empty());
        continue;
      }
      ++planned;
      ASSERT_GE(plan.to_pregrasp.size(), 2u);
      EXPECT_EQ(plan.to_pregrasp.front(), arm.home());
      EXPECT_EQ(plan.to_pregrasp.back(), plan.approach.front());
      EXPECT_EQ(plan.approach.back(), plan.lift.front());
      EXPECT_GT(plan.base_retreat, 0.0);
      // Replayed: the path to the pregrasp with the object an obstacle, the approach touching it.
      ArmCollisionChecker& check = replay.checker();
      check.Expect({});
      check.SyncScene(world.data());
      replay.SetStand(check.data(), plan.stand);
      replay.SetFingers(check.data(), plan.grasp.opening);  // the gripper as the removal has it
      const auto replayed = [&](const std::vector<Eigen::VectorXd>& path, const char* what) {
        for (size_t k = 0; k + 1 < path.size(); ++k) {
          for (int i = 0; i <= 50; ++i) {
            const Eigen::VectorXd q = path[k] + (i / 50.0) * (path[k + 1] - path[k]);
            EXPECT_TRUE(check.Valid(q)) << what << " of object " << o << " hits " << check.last_contact();
          }
        }
      };
      check.Expect({});
      replayed(plan.to_pregrasp, "the path to the grasp");
      check.Expect({.touched = body});
      replayed(plan.approach, "the approach");
      const RemovalPlan again = arm.PlanRemoval(world.data(), body, box, world.container_frame(c), domain.containers[static_cast<size_t>(c)].interior, 5);
      ASSERT_TRUE(again.ok());
      ASSERT_EQ(again.to_pregrasp.size(), plan.to_pregrasp.size());
      for (size_t k = 0; k < plan.to_pregrasp.size(); ++k) EXPECT_EQ(again.to_pregrasp[k], plan.to_pregrasp[k]);
      EXPECT_EQ(again.approach, plan.approach);
      EXPECT_EQ(again.lift, plan.lift);
      // Timed within the URDF's velocity limits.
      const Trajectory timed = arm.Timed(plan.to_pregrasp);
      EXPECT_GT(timed.duration(), 0.0);
      EXPECT_LT(timed.duration(), 30.0);
    }
  }
  std::cerr << planned << " of " << front << " front objects planned\n";
  EXPECT_GE(front, 5);
  EXPECT_GE(planned, (front * 8) / 10);
}

// IK on the robot alone (RobotKinematicsMjcf) is IK on the scene, to the last bit: the tool's pose and its Jacobian's
// inputs for random arm configurations, then every removal plan of a domain's front objects
// (refusals included), waypoint for waypoint, by two manipulators that differ only in where their IK runs.
TEST_F(ArmRemovalTest, IkOnTheRobotAlonePlansExactlyAsOnTheScene) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(1, 4, Type("cup"));
  const MujocoWorldOptions options = CounterPr2Options();
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  SceneOptions scene;
  scene.robot_mjcf = UrdfToMjcf(options.robot_urdf, options.robot_extras);
  const MjModelPtr alone = LoadMjcfString(RobotKinematicsMjcf(scene), "robot alone");
  ASSERT_LT(alone->nbody, world.model()->nbody / 2) << "the robot alone should be a small part of the scene";

  // Kinematics: the same robot state gives the same tool pose and the same subtree centre of mass (which the
  // Jacobians are taken about).
  ArmManipulator on_scene(world.model(), Arm());
  const ArmInModel alone_arm = BindArm(alone.get(), on_scene.arm().chain, "base_footprint", "test");
  MjDataPtr alone_data(mj_makeData(alone.get()));
  mjData* d = on_scene.checker().data();
  on_scene.checker().SyncScene(world.data());
  on_scene.SetStand(d, {0.4, -0.6, M_PI / 2, 0.15});
  for (int j = 0; j < alone->njnt; ++j) {
    const int w = mj_name2id(world.model(), mjOBJ_JOINT, mj_id2name(alone.get(), mjOBJ_JOINT, j));
    ASSERT_GE(w, 0);
    alone_data->qpos[alone->jnt_qposadr[j]] = d->qpos[world.model()->jnt_qposadr[w]];
  }
  Rng rng(7);
  const mjModel* m = on_scene.checker().model();
  const int root_scene = mj_name2id(m, mjOBJ_BODY, "base_footprint");
  const int root_alone = mj_name2id(alone.get(), mjOBJ_BODY, "base_footprint");
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(on_scene.arm().chain.dof());
    for (int i = 0; i < q.size(); ++i) {
      const auto& joint = on_scene.arm().chain.joints[static_cast<size_t>(i)];
      const double lo = std::max(joint.lower, -3.0), hi = std::min(joint.upper, 3.0);
      q[i] = lo + rng.Uniform() * (hi - lo);
    }
    on_scene.arm().Set(d, q);
    alone_arm.Set(alone_data.get(), q);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_kinematics(alone.get(), alone_data.get());
    mj_comPos(alone.get(), alone_data.get());
    const ToolPose a = ToolPoseIn(d, on_scene.arm()), b = ToolPoseIn(alone_data.get(), alone_arm);
    ASSERT_EQ(a.position, b.position) << "configuration " << k;
    ASSERT_EQ(a.rotation, b.rotation) << "configuration " << k;
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(d->subtree_com[3 * root_scene + i], alone_data->subtree_com[3 * root_alone + i]) << "configuration " << k;
    }
  }

  // Plans.
  ArmManipulator scene_ik(world.model(), Arm());
  ArmManipulator alone_ik(world.model(), Arm(), alone.get());
  const std::vector<bool> seen(domain.objects.size(), true), removed(domain.objects.size(), false);
  int planned = 0, refused = 0;
  for (int c = 0; c < 4; ++c) {
    for (int o : domain.ObjectsIn(c)) {
      const Box3& box = domain.objects[static_cast<size_t>(o)].box;
      // The front rows, and deeper ones until one is refused (each refusal costs both seconds).
      if (box.min[1] > 0.12 && (box.min[1] > 0.25 || refused > 0)) continue;
      const int body = mj_name2id(world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str());
      const auto& interior = domain.containers[static_cast<size_t>(c)].interior;
      const RemovalPlan a = scene_ik.PlanRemoval(world.data(), body, box, world.container_frame(c), interior, 11);
      const RemovalPlan b = alone_ik.PlanRemoval(world.data(), body, box, world.container_frame(c), interior, 11);
      ASSERT_EQ(a.status, b.status) << "object " << o;
      EXPECT_EQ(a.why, b.why) << "object " << o;
      (a.ok() ? planned : refused)++;
      if (!a.ok()) continue;
      EXPECT_EQ(a.stand.x, b.stand.x);
      EXPECT_EQ(a.stand.torso, b.stand.torso);
      EXPECT_EQ(a.grasp.grasp.position, b.grasp.grasp.position) << "object " << o;
      EXPECT_EQ(a.to_pregrasp, b.to_pregrasp) << "object " << o;
      EXPECT_EQ(a.approach, b.approach) << "object " << o;
      EXPECT_EQ(a.lift, b.lift) << "object " << o;
      EXPECT_EQ(a.to_home, b.to_home) << "object " << o;
      EXPECT_EQ(a.base_retreat, b.base_retreat) << "object " << o;
    }
  }
  std::cerr << planned << " planned, " << refused << " refused by both\n";
  EXPECT_GE(planned, 5);
  EXPECT_EQ(refused, 1) << "the refusal path went unchecked";
}

TEST_F(ArmRemovalTest, BadArmOptionsAreRefusedByName) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(0, 4, Type("cup"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), CounterPr2Options());
  ArmOptions options = Arm();
  options.source = "suite.json";
  options.side = "middle";
  testing::ExpectInputError([&] { ArmManipulator(world.model(), options); }, {"suite.json", "side"});
  options.side = "r";
  options.planner.planner = "nope";
  testing::ExpectInputError([&] { ArmManipulator(world.model(), options); }, {"suite.json", "planner.planner", "unknown planner 'nope'"});
  options.planner.planner = "rrtconnect";
  options.planner.params = {{"nope", "1"}};
  testing::ExpectInputError([&] { ArmManipulator(world.model(), options); },
                            {"suite.json", "planner.params.nope", "has no parameter 'nope'"});
  options.planner.params = {{"range", "fast"}};
  testing::ExpectInputError([&] { ArmManipulator(world.model(), options); },
                            {"suite.json", "planner.params.range", "not 'fast'"});
  options.planner.params.clear();
  options.max_acceleration = -1;
  testing::ExpectInputError([&] { ArmManipulator(world.model(), options); }, {"suite.json", "max_acceleration"});
  // A scene without the robot has no arm to bind.
  MujocoWorld bare(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  testing::ExpectInputError([&] { ArmManipulator(bare.model(), Arm()); }, {"link base_footprint", "not in the scene"});
}

TEST_F(ArmRemovalTest, TheFloorHeightOptionPlacesTheCupboards) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(0, 4, Type("cup"));
  MujocoWorld counter(domain, KitchenCatalog(), KitchenObjects(), CounterPr2Options());
  for (int c = 0; c < counter.num_containers(); ++c) EXPECT_EQ(counter.ContainerOrigin(c).z(), 1.0);
  MujocoWorldOptions bad = Pr2Options();
  bad.floor_height = 0.1;
  testing::ExpectInputError([&] { MujocoWorld(domain, KitchenCatalog(), KitchenObjects(), bad); }, {"floor_height"});
}

}  // namespace
}  // namespace rummage
