// The MuJoCo world's pr2-arm removals (env/mujoco/arm_removal.cc): the arm takes objects out onto the side table
// with the physics running; its failures are refusals that leave the world as it was; costs are seconds and the
// estimate matches what is executed; everything repeats by seed; bad suite options are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "benchmark/runner/suite.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/manipulation/arm_remover.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "planners/policy_registry.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenObjects;
const auto Type = testing::KitchenType;
using ArmExecutionTest = testing::EglTest;

// Cupboards at counter height, where the PR2's arm reaches in.
MujocoWorldOptions ArmWorldOptions() {
  MujocoWorldOptions options = testing::Pr2WorldOptions();
  options.floor_height = 1.0;
  options.removal = RemovalStrategy::kPr2Arm;
  return options;
}

std::vector<double> Qpos(const MujocoWorld& world) {
  return std::vector<double>(world.data()->qpos, world.data()->qpos + world.model()->nq);
}

void LookEverywhere(MujocoWorld& world) {
  for (int c = 0; c < world.num_containers(); ++c) ASSERT_TRUE(world.Step(Action::Look(c)).ok);
}

bool ArmRefusal(Refusal r) {
  return r == Refusal::kNoIk || r == Refusal::kNoPath || r == Refusal::kDropped || r == Refusal::kArmCollision;
}

// The half height of object o's domain box.
double HalfHeight(const Domain& domain, int o) {
  const Box3& box = domain.objects[static_cast<size_t>(o)].box;
  return 0.5 * (box.max[2] - box.min[2]);
}

// Every removable object of a domain, in turn: those the arm takes out end up standing on their side-table slot;
// the others stay where they were; the neighbours move by less than 2 cm; the cost is the executed seconds and
// matches what ActionCost said before (the cached plan); a refused removal leaves every pose unchanged.
TEST_F(ArmExecutionTest, TheArmTakesObjectsOutOntoTheSideTable) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(1, 4, Type("cup"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
  world.Reset(11);
  LookEverywhere(world);
  int removed = 0, refused = 0;
  for (int c = 0; c < world.num_containers() && removed < 3; ++c) {
    for (int o : world.RemovableObjects(c)) {
      if (removed >= 3) break;
      const double estimate = world.ActionCost(Action::Remove(o));
      const std::vector<double> before = Qpos(world);
      const double time_before = world.data()->time;
      const StepResult step = world.Step(Action::Remove(o));
      if (!step.ok) {
        ++refused;
        std::cerr << "object " << o << ": " << RefusalName(step.info.refusal) << ": " << step.info.refusal_text << "\n";
        EXPECT_TRUE(ArmRefusal(step.info.refusal)) << RefusalName(step.info.refusal);
        EXPECT_FALSE(step.info.refusal_text.empty());
        EXPECT_EQ(Qpos(world), before) << "a refused removal moved something";
        EXPECT_EQ(world.data()->time, time_before);
        EXPECT_FALSE(world.IsRemoved(o));
        EXPECT_EQ(world.ActionCost(Action::Remove(o)), std::numeric_limits<double>::infinity());
        continue;
      }
      ASSERT_TRUE(std::isfinite(estimate));
      EXPECT_TRUE(world.IsRemoved(o));
      EXPECT_GT(step.cost, 5.0);  // seconds: reaching in, backing out, carrying, tucking
      EXPECT_EQ(step.info.motion_s, step.cost);
      EXPECT_NEAR(step.cost, estimate, 1e-9) << "the estimate is the cached plan's own timing";
      EXPECT_EQ(step.info.extras.at("arm_cost_estimate_s"), estimate);
      EXPECT_GT(world.data()->time - time_before, 2.0);  // the motion was simulated
      EXPECT_LT(step.info.disturbance_m, 0.02) << "object " << o;
      // On its slot, upright, at rest.
      const Eigen::Vector3d slot = SideTableSlot(removed);
      const int q = world.model()->jnt_qposadr[world.model()->body_jntadr[mj_name2id(
          world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())]];
      const double* p = world.data()->qpos + q;
      EXPECT_NEAR(p[0], slot.x(), 0.02);
      EXPECT_NEAR(p[1], slot.y(), 0.02);
      EXPECT_NEAR(p[2] - slot.z(), HalfHeight(domain, o), 0.02);
      EXPECT_GT(1.0 - 2.0 * (p[4] * p[4] + p[5] * p[5]), 0.99);  // its z axis (quaternion w, x, y, z) still up
      ++removed;
    }
  }
  std::cerr << removed << " removed by the arm, " << refused << " refused\n";
  EXPECT_GE(removed, 3);
}

// Each way an arm removal can fail is a typed refusal with a reason, and the world is unchanged afterwards.
TEST_F(ArmExecutionTest, EachFailureKindIsARefusalThatLeavesTheWorldAsItWas) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(1, 4, Type("cup"));
  const auto first_planned = [](MujocoWorld& world) {
    for (int c = 0; c < world.num_containers(); ++c) {
      for (int o : world.RemovableObjects(c)) {
        if (world.ArmPlan(o).ok()) return o;
      }
    }
    return -1;
  };
  const auto expect_refused = [](MujocoWorld& world, int o, Refusal kind, const char* text) {
    const std::vector<double> before = Qpos(world);
    const StepResult step = world.Step(Action::Remove(o));
    EXPECT_FALSE(step.ok);
    EXPECT_EQ(step.info.refusal, kind) << RefusalName(step.info.refusal) << ": " << step.info.refusal_text;
    EXPECT_NE(step.info.refusal_text.find(text), std::string::npos) << step.info.refusal_text;
    EXPECT_EQ(Qpos(world), before);
    EXPECT_FALSE(world.IsRemoved(o));
  };
  {  // Out of reach: cupboards far above the arm.
    MujocoWorldOptions high = ArmWorldOptions();
    high.floor_height = 2.0;
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), high);
    LookEverywhere(world);
    const std::vector<int> removable = world.RemovableObjects(0);
    ASSERT_FALSE(removable.empty());
    expect_refused(world, removable[0], Refusal::kNoIk, "grasp");
    // Refused by both arms (the default): the right arm's refusal, with both arms' reasons.
    const std::string& why = world.ArmPlan(removable[0]).why;
    EXPECT_EQ(why.rfind("right arm: ", 0), 0u) << why;
    EXPECT_NE(why.find("; left arm: "), std::string::npos) << why;
  }
  // The first removable object whose plan found no path, or -1.
  const auto first_pathless = [](MujocoWorld& world) {
    for (int c = 0; c < world.num_containers(); ++c) {
      for (int candidate : world.RemovableObjects(c)) {
        if (world.ArmPlan(candidate).status == RemovalPlanStatus::kNoPath) return candidate;
      }
    }
    return -1;
  };
  {  // No planning work left to find a path: refused, the same on any machine, with no warning.
    MujocoWorldOptions frugal = ArmWorldOptions();
    frugal.arm.planner.work_limit = 100;
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), frugal);
    LookEverywhere(world);
    const int o = first_pathless(world);
    ASSERT_GE(o, 0) << "no removal ran out of planning work";
    EXPECT_NE(world.ArmPlan(o).why.find("(work_limit)"), std::string::npos) << world.ArmPlan(o).why;
    EXPECT_EQ(world.ArmPlan(o).time_guard_hits, 0);
    const StepResult step = world.Step(Action::Remove(o));
    EXPECT_EQ(step.info.refusal, Refusal::kNoPath);
    EXPECT_EQ(step.info.physics_warnings.count(kArmTimeGuardWarning), 0u);
  }
  {  // The wall-clock guard cuts planning short: refused, and the step that reports the planning warns that its
     // outcome depended on the clock.
    MujocoWorldOptions hurried = ArmWorldOptions();
    hurried.arm.planner.time_limit = 1e-7;
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), hurried);
    LookEverywhere(world);
    const int o = first_pathless(world);
    ASSERT_GE(o, 0) << "no removal ran out of planning time";
    EXPECT_GT(world.ArmPlan(o).time_guard_hits, 0);
    EXPECT_NE(world.ArmPlan(o).why.find("(timeout)"), std::string::npos) << world.ArmPlan(o).why;
    const std::vector<double> before = Qpos(world);
    const StepResult step = world.Step(Action::Remove(o));
    EXPECT_EQ(step.info.refusal, Refusal::kNoPath);
    EXPECT_EQ(Qpos(world), before);
    ASSERT_EQ(step.info.physics_warnings.count(kArmTimeGuardWarning), 1u) << step.info.refusal_text;
    EXPECT_GE(step.info.physics_warnings.at(kArmTimeGuardWarning), world.ArmPlan(o).time_guard_hits);
    // Plans made for cost queries and followed by a look: the look reports their warnings, once.
    world.Reset(0);
    LookEverywhere(world);
    const double cost = world.ActionCost(Action::Remove(o));  // plans o again (a new scene after the reset)
    EXPECT_TRUE(std::isinf(cost));
    const StepResult look = world.Step(Action::Look(0));
    ASSERT_EQ(look.info.physics_warnings.count(kArmTimeGuardWarning), 1u);
    EXPECT_GE(look.info.physics_warnings.at(kArmTimeGuardWarning), 1);
    EXPECT_EQ(world.Step(Action::Look(0)).info.physics_warnings.count(kArmTimeGuardWarning), 0u);
  }
  {  // The object is gone from where the removal was planned: the grasp closes on nothing.
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
    LookEverywhere(world);
    const int o = first_planned(world);
    ASSERT_GE(o, 0);
    const int q = world.model()->jnt_qposadr[world.model()->body_jntadr[mj_name2id(
        world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())]];
    world.mutable_data()->qpos[q + 0] += 5.0;  // to the floor far beside the cupboards
    world.mutable_data()->qpos[q + 2] = 0.1;
    mj_forward(world.model(), world.mutable_data());
    expect_refused(world, o, Refusal::kDropped, "before it could hold it");
  }
  {  // The side table moved into the arm's way.
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
    LookEverywhere(world);
    const int o = first_planned(world);
    ASSERT_GE(o, 0);
    const RemovalPlan& plan = world.ArmPlan(o);
    mjModel* m = world.mutable_model();
    const int table = mj_name2id(m, mjOBJ_BODY, "side_table");
    const int top = mj_name2id(m, mjOBJ_GEOM, "side_table_top");
    ASSERT_GE(table, 0);
    ASSERT_GE(top, 0);
    const Eigen::Vector3d at = Eigen::Map<const Eigen::Vector3d>(world.data()->geom_xpos + 3 * top);
    const Eigen::Vector3d shift = plan.grasp.pregrasp.position - at;
    for (int a = 0; a < 3; ++a) m->body_pos[3 * table + a] += shift[a];
    mj_forward(m, world.mutable_data());
    expect_refused(world, o, Refusal::kArmCollision, "side_table");
    for (int a = 0; a < 3; ++a) m->body_pos[3 * table + a] -= shift[a];
  }
}

// The same seed gives the same removals, poses and costs, whether or not a policy asked ActionCost first.
TEST_F(ArmExecutionTest, RemovalsRepeatBySeedWhateverWasAskedBefore) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2, 4, Type("cup"));
  const auto run = [&](bool ask_costs) {
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
    world.Reset(5);
    LookEverywhere(world);
    std::vector<double> costs;
    for (int c = 0; c < world.num_containers() && costs.size() < 2; ++c) {
      const std::vector<int> removable = world.RemovableObjects(c);
      if (ask_costs) {  // as a cost-aware policy asks, here about this cupboard's objects and the next one's
        for (int other : {c, (c + 1) % world.num_containers()}) {
          for (int o : world.RemovableObjects(other)) world.ActionCost(Action::Remove(o));
        }
      }
      for (int o : removable) {
        const StepResult step = world.Step(Action::Remove(o));
        costs.push_back(step.ok ? step.cost : -static_cast<double>(step.info.refusal));
        if (step.ok) break;
      }
    }
    std::vector<double> state = Qpos(world);
    state.insert(state.end(), costs.begin(), costs.end());
    state.push_back(world.data()->time);
    return state;
  };
  const std::vector<double> plain = run(false);
  EXPECT_EQ(run(false), plain);
  EXPECT_EQ(run(true), plain);
}

// Either arm removes. A world with the left arm alone takes front objects out onto the side table, the right arm
// staying tucked throughout. With both arms (the default), the right plans first, so the plans the right arm makes
// are those of a right-arm world. (A refusal by both arms names both: EachFailureKindIsARefusalThatLeaves...)
TEST_F(ArmExecutionTest, EitherArmRemovesTheRightArmFirst) {
  const Domain domain = KitchenDomainGenerator(KitchenCatalog(), KitchenDomainOptions{}, "bench").Generate(0, 4, Type("cup"));
  MujocoWorldOptions left_only = ArmWorldOptions();
  left_only.arms = "l";
  MujocoWorld left(domain, KitchenCatalog(), KitchenObjects(), left_only);
  left.Reset(3);
  LookEverywhere(left);
  const mjModel* m = left.model();
  std::vector<int> right_joints;
  for (const char* name : {"r_shoulder_pan_joint", "r_shoulder_lift_joint", "r_upper_arm_roll_joint", "r_elbow_flex_joint",
                           "r_forearm_roll_joint", "r_wrist_flex_joint", "r_wrist_roll_joint"}) {
    right_joints.push_back(m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name)]);
  }
  const auto right_arm = [&](const MujocoWorld& w) {
    std::vector<double> q;
    for (int a : right_joints) q.push_back(w.data()->qpos[a]);
    return q;
  };
  const std::vector<double> tucked = right_arm(left);
  int removed = 0;
  for (int c = 0; c < left.num_containers() && removed < 2; ++c) {
    for (int o : left.RemovableObjects(c)) {
      if (!left.ArmPlan(o).ok()) continue;
      EXPECT_EQ(left.ArmPlan(o).side, "l");
      const StepResult step = left.Step(Action::Remove(o));
      ASSERT_TRUE(step.ok) << step.info.refusal_text;
      EXPECT_TRUE(left.IsRemoved(o));
      const int q = m->jnt_qposadr[m->body_jntadr[mj_name2id(m, mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())]];
      const Eigen::Vector3d slot = SideTableSlot(removed);
      EXPECT_NEAR(left.data()->qpos[q], slot.x(), 0.02);
      EXPECT_NEAR(left.data()->qpos[q + 1], slot.y(), 0.02);
      for (size_t j = 0; j < tucked.size(); ++j) EXPECT_NEAR(right_arm(left)[j], tucked[j], 1e-4) << "the right arm moved";
      ++removed;
      break;
    }
  }
  EXPECT_EQ(removed, 2);

  MujocoWorldOptions right_only = ArmWorldOptions();
  right_only.arms = "r";
  MujocoWorld both(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions()), right(domain, KitchenCatalog(), KitchenObjects(), right_only);
  EXPECT_EQ(ArmWorldOptions().arms, "both");
  both.Reset(3);
  right.Reset(3);
  int compared = 0;
  for (int o : {0, 9, 10}) {  // front objects of cupboard 0
    const RemovalPlan& r = right.ArmPlan(o);
    if (!r.ok()) continue;
    ++compared;
    EXPECT_EQ(both.ArmPlan(o).side, "r");
    EXPECT_EQ(both.ArmPlan(o).approach, r.approach);
  }
  EXPECT_GE(compared, 1);
}

// Looks cost the drive, the torso and the head: nothing to look where the robot already looks, more farther away.
TEST_F(ArmExecutionTest, LooksCostTheRobotsTravel) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(0, 4, Type("cup"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
  const StepResult first = world.Step(Action::Look(0));
  ASSERT_TRUE(first.ok);
  EXPECT_EQ(first.info.motion_s, first.cost);
  EXPECT_EQ(world.ActionCost(Action::Look(0)), 0.0);
  const double next = world.ActionCost(Action::Look(1)), far = world.ActionCost(Action::Look(3));
  EXPECT_GT(next, 0.0);
  EXPECT_GT(far, next);
  const StepResult step = world.Step(Action::Look(1));
  EXPECT_EQ(step.cost, next);
  // A scripted world's looks are free and its removals follow the cost model.
  MujocoWorldOptions scripted = ArmWorldOptions();
  scripted.removal = RemovalStrategy::kScripted;
  MujocoWorld plain(domain, KitchenCatalog(), KitchenObjects(), scripted);
  EXPECT_EQ(plain.ActionCost(Action::Look(3)), 0.0);
  EXPECT_EQ(plain.ActionCost(Action::Remove(0)), std::numeric_limits<double>::infinity()) << "not seen yet";
  ASSERT_TRUE(plain.Step(Action::Look(0)).ok);
  ASSERT_FALSE(plain.RemovableObjects(0).empty());
  EXPECT_EQ(plain.ActionCost(Action::Remove(plain.RemovableObjects(0).front())), 1.0);
}

std::string SuiteWith(const std::string& mujoco_extra) {
  return R"({"name": "arm", "version": 1, "world": "mujoco", "catalog": ")" +
         testing::SourcePath("models/objects/catalog.json") +
         R"(", "generator": {"name": "kitchen", "containers": 4, "training_containers": 9},
    "mujoco": {"robot_urdf": ")" + testing::SourcePath("models/robots/pr2/pr2.urdf") + R"(", "robot_extras": ")" +
         testing::SourcePath("models/robots/pr2/pr2_mjcf.json") + R"(")" + mujoco_extra + R"(},
    "policies": [{"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1})";
}

TEST_F(ArmExecutionTest, BadArmSuiteOptionsAreRefusedWithFileAndField) {
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  WorldRegistry worlds;
  RegisterShelfWorld(worlds);
  RegisterMujocoWorld(worlds);
  const auto load = [&](const std::string& extra) {
    const std::string path = testing::WriteTempFile("arm_suite.json", SuiteWith(extra));
    return [&policies, &worlds, path] { LoadSuite(path, policies, worlds); };
  };
  const std::string file = "arm_suite.json";
  testing::ExpectInputError(load(R"(, "removal": "teleport")"), {file, "mujoco.removal", "unknown removal \"teleport\""});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm": "middle")"), {file, "mujoco.arm", "\"r\", \"l\" or \"both\""});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner": "teleport")"),
                            {file, "mujoco.arm_planner", "unknown planner 'teleport'"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_time_limit": 0)"), {file, "mujoco.arm_time_limit"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_work_limit": 99)"), {file, "mujoco.arm_work_limit"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_work_limit": 2000.5)"),
                            {file, "mujoco.arm_work_limit", "expected an integer"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner_params": {"nope": 1})"),
                            {file, "mujoco.arm_planner_params.nope"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner_params": {"range": "fast"})"),
                            {file, "mujoco.arm_planner_params.range", "fast"});
  // OMPL takes any number for range; the bounds are ours (the newcomer's -3 started the suite before).
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner_params": {"range": -3})"),
                            {file, "mujoco.arm_planner_params.range", "must be a number in (0, 10000], not '-3'"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner": "rrt", "arm_planner_params": {"goal_bias": 2})"),
                            {file, "mujoco.arm_planner_params.goal_bias", "[0, 1]"});
  testing::ExpectInputError(load(R"(, "removal": "pr2-arm", "arm_planner_params": [1])"),
                            {file, "mujoco.arm_planner_params", "must be an object"});
  // A good one loads.
  const std::string good = testing::WriteTempFile(
      "arm_suite_good.json", SuiteWith(R"(, "removal": "pr2-arm", "arm_planner": "rrt", "arm_planner_params": {"range": 0.4})"));
  EXPECT_NO_THROW(LoadSuite(good, policies, worlds));
  // Without a robot there is no arm.
  const std::string bare = testing::WriteTempFile(
      "arm_suite_bare.json",
      R"({"name": "arm", "version": 1, "world": "mujoco", "catalog": ")" + testing::SourcePath("models/objects/catalog.json") +
          R"(", "generator": {"name": "kitchen", "containers": 4, "training_containers": 9}, "mujoco": {"removal": "pr2-arm"},
          "policies": [{"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1})");
  testing::ExpectInputError([&] { LoadSuite(bare, policies, worlds); }, {"arm_suite_bare.json", "mujoco.removal", "need the robot"});
}

// Breaks the simulation during the arm's first removal: at its 200th physics frame (the arm on its way in), a NaN
// velocity on another object of the same cupboard, which the removal simulates (the other cupboards' objects are
// held still).
class DivergeDuringTheFirstRemoval final : public EpisodeObserver {
 public:
  explicit DivergeDuringTheFirstRemoval(MujocoWorld& world) : world_(world) {}
  void OnDecision(const SearchContext&, const Decision& decision) override {
    if (decision.status == Decision::Status::kAct && decision.action.kind == Action::Kind::kRemove && object_ < 0) {
      object_ = decision.action.object;
    }
  }
  void OnPhysicsFrame(const PhysicsFrame&) override {
    if (object_ < 0 || broken_ || ++frames_ < 200) return;
    const int container = world_.domain().objects[static_cast<size_t>(object_)].container;
    for (size_t o = 0; o < world_.domain().objects.size(); ++o) {
      if (static_cast<int>(o) == object_ || world_.domain().objects[o].container != container) continue;
      const std::string name = "object_" + std::to_string(o);
      const int body = mj_name2id(world_.model(), mjOBJ_BODY, name.c_str());
      world_.mutable_data()->qvel[world_.model()->jnt_dofadr[world_.model()->body_jntadr[body]]] = std::nan("");
      broken_ = true;
      return;
    }
  }

 private:
  MujocoWorld& world_;
  int object_ = -1, frames_ = 0;
  bool broken_ = false;
};

// A scene that diverges during an arm removal ends its episode as physics_unstable, with the engine's warning
// counted; the episode returns (a suite goes on with its next trial).
TEST_F(ArmExecutionTest, ASceneThatDivergesDuringARemovalIsPhysicsUnstable) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  int tried = 0;
  // The first domain whose first looks do not show the target (rendering may, where the front layer leaves a gap).
  for (uint64_t index = 1; index < 12; ++index) {
    const Domain domain = generator.Generate(1, index, Type("cup"));
    MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), ArmWorldOptions());
    world.Reset(3);
    const auto policy = registry.Create("systematic", registry.ValidateParams("systematic", nullptr, "t", "p"));
    SearchBelief belief(testing::KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
    Rng rng(1);
    DivergeDuringTheFirstRemoval diverge(world);
    const EpisodeResult episode =
        RunEpisode(world, *policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{}, &diverge);
    if (episode.planning_ms.empty()) continue;  // found by the first looks: no removal to break
    ++tried;
    EXPECT_EQ(episode.status, EpisodeStatus::kPhysicsUnstable) << EpisodeStatusName(episode.status) << ": " << episode.detail;
    EXPECT_GT(episode.physics_warnings.count("bad_qvel"), 0u);
    EXPECT_LE(episode.removals.size(), 1u);
    break;
  }
  EXPECT_EQ(tried, 1) << "no domain needed a removal";
}

}  // namespace
}  // namespace rummage
