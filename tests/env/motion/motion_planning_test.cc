// Arm planning without MuJoCo: the URDF arm chain, OMPL planning in joint space with a validity function, and
// the time parameterisation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "env/motion/arm_chain.h"
#include "env/motion/joint_space_planner.h"
#include "env/motion/planner_param_bounds.h"
#include "env/motion/trajectory.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

const std::string kPr2 = testing::SourcePath("models/robots/pr2/pr2.urdf");

TEST(ArmChainTest, ThePr2sRightArmIsItsSevenJointsWithTheUrdfsLimits) {
  const ArmChain arm = ReadArmChain(kPr2, "torso_lift_link", "r_gripper_tool_frame");
  ASSERT_EQ(arm.dof(), 7);
  const char* names[] = {"r_shoulder_pan_joint", "r_shoulder_lift_joint", "r_upper_arm_roll_joint",
                         "r_elbow_flex_joint",   "r_forearm_roll_joint",  "r_wrist_flex_joint",
                         "r_wrist_roll_joint"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(arm.joints[static_cast<size_t>(i)].name, names[i]);
  EXPECT_DOUBLE_EQ(arm.joints[0].lower, -2.2854);
  EXPECT_DOUBLE_EQ(arm.joints[0].upper, 0.7146);
  EXPECT_DOUBLE_EQ(arm.joints[0].max_velocity, 2.088);
  EXPECT_TRUE(arm.joints[4].continuous);
  EXPECT_DOUBLE_EQ(arm.joints[4].lower, -M_PI);
  EXPECT_DOUBLE_EQ(arm.joints[4].upper, M_PI);
  EXPECT_FALSE(arm.joints[3].continuous);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 10.0);
  EXPECT_FALSE(arm.WithinLimits(q));
  EXPECT_TRUE(arm.WithinLimits(arm.Clamp(q)));
}

TEST(ArmChainTest, BadChainsAreRefusedNamingTheFileAndTheLink) {
  testing::ExpectInputError([] { ReadArmChain(kPr2, "torso_lift_link", "r_hand"); }, {kPr2, "link r_hand", "no such link"});
  testing::ExpectInputError([] { ReadArmChain(kPr2, "nowhere", "r_gripper_tool_frame"); }, {kPr2, "link nowhere"});
  testing::ExpectInputError([] { ReadArmChain(kPr2, "l_shoulder_pan_link", "r_gripper_tool_frame"); },
                            {kPr2, "link r_gripper_tool_frame", "not below link l_shoulder_pan_link"});
  testing::ExpectInputError([] { ReadArmChain(kPr2, "r_wrist_roll_link", "r_gripper_tool_frame"); },
                            {kPr2, "no movable joint"});
  testing::ExpectInputError([] { ReadArmChain("/no/robot.urdf", "a", "b"); }, {"/no/robot.urdf", "cannot open"});
  const std::string unlimited = testing::WriteTempFile(
      "unlimited.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"continuous\"><parent "
      "link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint></robot>");
  testing::ExpectInputError([&] { ReadArmChain(unlimited, "a", "b"); }, {unlimited, "joint j limit"});
}

// A 2-D arm whose configuration space has a wall with a gap: x in [-1, 1], y in [-1, 1], invalid where
// |x| < 0.1 unless y > 0.6.
ArmChain Planar() {
  ArmChain chain;
  chain.joints = {{"x", -1.0, 1.0, 1.0, false}, {"y", -1.0, 1.0, 2.0, false}};
  return chain;
}
bool OutsideWall(const Eigen::VectorXd& q) { return std::abs(q[0]) >= 0.1 || q[1] > 0.6; }

TEST(JointSpacePlannerTest, PathsGoRoundTheWallAndEverySegmentIsValidWhenCheckedFinely) {
  JointSpacePlanner planner(Planar(), OutsideWall, {}, "test");
  const Eigen::Vector2d start(-0.8, -0.8), goal(0.8, -0.8);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const PlanResult plan = planner.Plan(start, goal, seed);
    ASSERT_TRUE(plan.ok()) << PlanStatusName(plan.status);
    ASSERT_GE(plan.waypoints.size(), 3u);  // the straight line crosses the wall
    EXPECT_EQ(plan.waypoints.front(), Eigen::VectorXd(start));
    EXPECT_EQ(plan.waypoints.back(), Eigen::VectorXd(goal));
    EXPECT_GT(plan.validity_checks, 0);
    for (size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
      for (int i = 0; i <= 1000; ++i) {  // far finer than the planner's own resolution (0.005 of 2)
        const Eigen::VectorXd q = plan.waypoints[k] + (i / 1000.0) * (plan.waypoints[k + 1] - plan.waypoints[k]);
        // The planner checks every 0.005 of the diagonal (0.014): a segment may clip the wall's corner by less than that.
        if (!OutsideWall(q)) {
          EXPECT_TRUE(std::abs(q[0]) >= 0.085 || q[1] > 0.585) << "seed " << seed << " crosses the wall at " << q.transpose();
        }
      }
    }
  }
}

TEST(JointSpacePlannerTest, TheSameSeedGivesTheSamePathWhateverRanBefore) {
  JointSpacePlanner planner(Planar(), OutsideWall, {}, "test");
  const Eigen::Vector2d start(-0.8, -0.8), goal(0.8, -0.8);
  const PlanResult first = planner.Plan(start, goal, 7);
  planner.Plan(start, goal, 8);
  planner.Plan(Eigen::Vector2d(-0.5, 0.0), goal, 9);
  JointSpacePlanner other(Planar(), OutsideWall, {}, "test");
  const PlanResult again = other.Plan(start, goal, 7);
  ASSERT_TRUE(first.ok() && again.ok());
  ASSERT_EQ(first.waypoints.size(), again.waypoints.size());
  for (size_t k = 0; k < first.waypoints.size(); ++k) EXPECT_EQ(first.waypoints[k], again.waypoints[k]);
  bool some_differ = false;  // and the seed matters
  for (uint64_t seed = 10; seed < 20 && !some_differ; ++seed) {
    const PlanResult p = planner.Plan(start, goal, seed);
    some_differ = p.waypoints.size() != first.waypoints.size() || p.waypoints[1] != first.waypoints[1];
  }
  EXPECT_TRUE(some_differ);
}

TEST(JointSpacePlannerTest, InvalidEndsAndUnreachableGoalsEndWithTheirStatus) {
  JointSpacePlanner planner(Planar(), OutsideWall, {}, "test");
  EXPECT_EQ(planner.Plan(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.8, 0), 1).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(planner.Plan(Eigen::Vector2d(0.8, 0.0), Eigen::Vector2d(0.05, 0), 1).status, PlanStatus::kInvalidGoal);
  // A closed wall: no path exists, so the planner gives up when its work budget is spent.
  PlannerSettings small;
  small.work_limit = 3000;
  const auto closed = [](const Eigen::VectorXd& q) { return std::abs(q[0]) >= 0.1; };
  JointSpacePlanner walled(Planar(), closed, small, "test");
  const PlanResult none = walled.Plan(Eigen::Vector2d(-0.8, 0), Eigen::Vector2d(0.8, 0), 1);
  EXPECT_EQ(none.status, PlanStatus::kWorkLimit);
  EXPECT_STREQ(PlanStatusName(none.status), "work_limit");
  EXPECT_TRUE(none.waypoints.empty());
  EXPECT_FALSE(none.time_guard_hit);
  // Its last iteration may finish past the budget by one extension's checks, no more.
  EXPECT_GE(none.solve_checks, small.work_limit);
  EXPECT_LT(none.solve_checks, small.work_limit + 1000);
  // The wall-clock guard stops a solve before its budget only when the budget is far more than the time allows,
  // and says so.
  PlannerSettings hurried;
  hurried.work_limit = 10000000;
  hurried.time_limit = 0.05;
  JointSpacePlanner guarded(Planar(), closed, hurried, "test");
  const PlanResult cut = guarded.Plan(Eigen::Vector2d(-0.8, 0), Eigen::Vector2d(0.8, 0), 1);
  EXPECT_EQ(cut.status, PlanStatus::kTimeout);
  EXPECT_TRUE(cut.time_guard_hit);
  EXPECT_LT(cut.solve_checks, hurried.work_limit);
  EXPECT_THROW(planner.Plan(Eigen::Vector2d(-2, 0), Eigen::Vector2d(0.8, 0), 1), std::invalid_argument);
  EXPECT_TRUE(planner.SegmentValid(Eigen::Vector2d(-0.8, 0.9), Eigen::Vector2d(0.8, 0.9)));
  EXPECT_FALSE(planner.SegmentValid(Eigen::Vector2d(-0.8, 0), Eigen::Vector2d(0.8, 0)));
}

// What a busy machine does to planning: every validity check takes longer. The work budget, not the clock, ends a
// solve, so the same seed gives the same outcome (solved or not, and the same path) at any speed. The budget is set
// where some seeds solve this narrow gap and some do not, so it is what decides.
TEST(JointSpacePlannerTest, TheWorkBudgetNotTheMachinesSpeedDecidesWhereASolveStops) {
  // A wall with a narrow gap: invalid where |x| < 0.1 unless y lies in (0.55, 0.6).
  const auto narrow = [](const Eigen::VectorXd& q) { return std::abs(q[0]) >= 0.1 || (q[1] > 0.55 && q[1] < 0.6); };
  long spin_until = 0;
  const auto slowed = [&](const Eigen::VectorXd& q) {
    for (volatile long k = 0; k < spin_until; k = k + 1) {
    }
    return narrow(q);
  };
  PlannerSettings settings;
  settings.work_limit = 400;
  JointSpacePlanner fast(Planar(), narrow, settings, "test");
  JointSpacePlanner slow(Planar(), slowed, settings, "test");
  const Eigen::Vector2d start(-0.8, -0.8), goal(0.8, -0.8);
  int solved = 0, unsolved = 0;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const PlanResult quick = fast.Plan(start, goal, seed);
    spin_until = static_cast<long>(seed % 3) * 20000;  // about 0, 20 and 40 microseconds more per check
    const PlanResult loaded = slow.Plan(start, goal, seed);
    EXPECT_EQ(quick.status, loaded.status) << "seed " << seed;
    EXPECT_EQ(quick.solve_checks, loaded.solve_checks) << "seed " << seed;
    ASSERT_EQ(quick.waypoints.size(), loaded.waypoints.size()) << "seed " << seed;
    for (size_t k = 0; k < quick.waypoints.size(); ++k) EXPECT_EQ(quick.waypoints[k], loaded.waypoints[k]);
    (quick.ok() ? solved : unsolved) += 1;
  }
  EXPECT_GT(solved, 0);
  EXPECT_GT(unsolved, 0) << "the budget never binds: make it smaller";
}

TEST(JointSpacePlannerTest, EveryOfferedPlannerSolvesAnOpenProblemInSevenJoints) {
  PlannerSettings settings;
  // Each planner gets 0.3 s, as before work budgets: whether it can solve at all is the question here, and the
  // optimizing planners (and FMT's sampling) go on until they are stopped.
  settings.work_limit = 10000000;
  settings.time_limit = 0.3;
  ArmChain seven;
  for (int i = 0; i < 7; ++i) seven.joints.push_back({"q" + std::to_string(i), -1.0, 1.0, 1.0, false});
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(7, -0.8), goal = Eigen::VectorXd::Constant(7, 0.8);
  // Invalid inside a ball around the origin, which the straight line crosses.
  const auto valid = [](const Eigen::VectorXd& q) { return q.norm() > 0.5; };
  for (const std::string& name : JointSpacePlanner::PlannerNames()) {
    settings.planner = name;
    JointSpacePlanner planner(seven, valid, settings, "test");
    const PlanResult plan = planner.Plan(start, goal, 3);
    EXPECT_TRUE(plan.ok()) << name;
    for (const Eigen::VectorXd& q : plan.waypoints) EXPECT_GT(q.norm(), 0.5) << name;
  }
  EXPECT_GE(JointSpacePlanner::PlannerNames().size(), 20u);
  EXPECT_TRUE(JointSpacePlanner::PlannerParams("rrtconnect").count("range"));
}

TEST(JointSpacePlannerTest, UnknownPlannersParametersAndValuesAreRefusedByName) {
  PlannerSettings s;
  s.planner = "rrt-connect";
  testing::ExpectInputError([&] { JointSpacePlanner(Planar(), OutsideWall, s, "suite.json"); },
                            {"suite.json", "planner", "unknown planner", "rrtconnect"});
  s.planner = "rrtconnect";
  s.params = {{"goal_bias", "0.1"}};
  testing::ExpectInputError([&] { JointSpacePlanner(Planar(), OutsideWall, s, "suite.json"); },
                            {"suite.json", "params.goal_bias", "no parameter", "range"});
  s.params = {{"range", "fast"}};
  testing::ExpectInputError([&] { JointSpacePlanner(Planar(), OutsideWall, s, "suite.json"); },
                            {"suite.json", "params.range", "must be a number in (0, 10000], not 'fast'"});
  s.params = {{"range", "0.2"}};
  JointSpacePlanner ok(Planar(), OutsideWall, s, "suite.json");
  EXPECT_TRUE(ok.Plan(Eigen::Vector2d(-0.8, -0.8), Eigen::Vector2d(0.8, -0.8), 1).ok());
  s.time_limit = 0.0;
  testing::ExpectInputError([&] { JointSpacePlanner(Planar(), OutsideWall, s, "suite.json"); }, {"suite.json", "time_limit"});
  s.time_limit = 1.0;
  for (int bad : {99, -1, 10000001}) {
    s.work_limit = bad;
    testing::ExpectInputError([&] { JointSpacePlanner(Planar(), OutsideWall, s, "suite.json"); },
                              {"suite.json", "work_limit", "[100, 10000000] validity checks"});
  }
  testing::ExpectInputError([] { JointSpacePlanner::PlannerParams("nope"); }, {"unknown planner 'nope'"});
}

// OMPL's ParamSet takes any number it can parse; the bounds are ours, and every parameter an offered planner declares
// has them (a parameter a new OMPL adds is refused until it gets bounds, never passed through unchecked).
TEST(JointSpacePlannerTest, EveryDeclaredParameterHasBoundsAndValuesOutsideThemAreRefused) {
  for (const std::string& planner : JointSpacePlanner::PlannerNames()) {
    for (const auto& [name, unused] : JointSpacePlanner::PlannerParams(planner)) {
      EXPECT_TRUE(HasPlannerParamBounds(name)) << planner << "." << name;
      PlannerSettings s;
      s.planner = planner;
      for (const char* bad : {"-1e9", "1e300", "nan", "", "x", "1 2"}) {
        s.params = {{name, bad}};
        const std::optional<OptionProblem> problem = PlannerParamsProblem(s);
        if (name == "cost_threshold" && std::string(bad) == "1e300") continue;  // no upper bound: OMPL's default is inf
        ASSERT_TRUE(problem) << planner << "." << name << " = '" << bad << "'";
        EXPECT_EQ(problem->key, name);
        EXPECT_NE(problem->message.find("must be"), std::string::npos) << problem->message;
      }
    }
  }
  PlannerSettings s;
  s.params = {{"range", "-3"}};  // the newcomer's value, accepted before
  ASSERT_TRUE(s.Problem());
  EXPECT_EQ(s.Problem()->key, "params.range");
  EXPECT_EQ(s.Problem()->message, "planner rrtconnect: range must be a number in (0, 10000], not '-3'");
  s.params = {{"range", "0"}};
  EXPECT_TRUE(s.Problem()) << "0 is OMPL's 'choose for me': leave the key out instead";
  s.planner = "rrt";
  s.params = {{"goal_bias", "1.5"}};
  ASSERT_TRUE(s.Problem());
  EXPECT_EQ(s.Problem()->message, "planner rrt: goal_bias must be a number in [0, 1], not '1.5'");
  s.params = {{"goal_bias", "1"}, {"intermediate_states", "true"}, {"range", "0.25"}};
  EXPECT_FALSE(s.Problem());
  s.planner = "prm";
  s.params = {{"max_nearest_neighbors", "300.0"}};  // an integral number is an integer
  EXPECT_FALSE(s.Problem());
  s.params = {{"max_nearest_neighbors", "2.5"}};
  ASSERT_TRUE(s.Problem());
  EXPECT_NE(s.Problem()->message.find("an integer in [1, 1000]"), std::string::npos);
  std::string ompl_text;
  EXPECT_FALSE(PlannerParamValueProblem("max_nearest_neighbors", "300.0", &ompl_text));
  EXPECT_EQ(ompl_text, "300");
  EXPECT_FALSE(PlannerParamValueProblem("intermediate_states", "false", &ompl_text));
  EXPECT_EQ(ompl_text, "0");
}

TEST(JointSpacePlannerTest, SettingsAreCheckedWithoutAnArmAsThePlannerWouldCheckThem) {
  // Every offered planner: the parameters it declares are taken, a name it does not declare is refused by that name.
  for (const std::string& name : JointSpacePlanner::PlannerNames()) {
    PlannerSettings s;
    s.planner = name;
    EXPECT_FALSE(s.Problem()) << name;
    s.params = {{"no_such_parameter", "1"}};
    const std::optional<OptionProblem> unknown = PlannerParamsProblem(s);
    ASSERT_TRUE(unknown) << name;
    EXPECT_EQ(unknown->key, "no_such_parameter");
    ASSERT_TRUE(s.Problem());
    EXPECT_EQ(s.Problem()->key, "params.no_such_parameter");
  }
  PlannerSettings s;
  s.params = {{"range", "fast"}};
  ASSERT_TRUE(PlannerParamsProblem(s));
  EXPECT_NE(PlannerParamsProblem(s)->message.find("not 'fast'"), std::string::npos);
  s.params = {{"range", "0.3"}};
  EXPECT_FALSE(s.Problem());
  s.planner = "nope";
  EXPECT_FALSE(PlannerParamsProblem(s));  // an unknown planner is the planner's problem, named first
  ASSERT_TRUE(s.Problem());
  EXPECT_EQ(s.Problem()->key, "planner");
  EXPECT_TRUE(UnknownPlannerProblem("nope"));
  EXPECT_FALSE(UnknownPlannerProblem("rrtconnect"));
}

TEST(TrajectoryTest, RandomPathsStayWithinTheLimitsAndPassEveryWaypointAtRest) {
  Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + static_cast<int>(rng.Below(7));
    Eigen::VectorXd vmax(n), amax(n);
    for (int i = 0; i < n; ++i) {
      vmax[i] = 0.2 + 3.0 * rng.Uniform();
      amax[i] = 0.5 + 4.0 * rng.Uniform();
    }
    std::vector<Eigen::VectorXd> waypoints;
    for (int k = 0, m = 1 + static_cast<int>(rng.Below(6)); k < m; ++k) {
      Eigen::VectorXd w(n);
      for (int i = 0; i < n; ++i) w[i] = (rng.Uniform() < 0.2 ? 0.0 : 2.0 * rng.Uniform() - 1.0) * (k % 3 == 0 ? 0.01 : 1.0);
      waypoints.push_back(w);
    }
    if (waypoints.size() > 2) waypoints[2] = waypoints[1];  // a segment of length zero
    const Trajectory trajectory(waypoints, vmax, amax);
    EXPECT_EQ(trajectory.Position(0.0), waypoints.front());
    EXPECT_EQ(trajectory.Position(trajectory.duration() + 1.0), waypoints.back());
    const double dt = 1e-4;
    Eigen::VectorXd previous_v = trajectory.Velocity(0.0);
    for (double t = dt; t < trajectory.duration(); t += dt) {
      const Eigen::VectorXd v = (trajectory.Position(t) - trajectory.Position(t - dt)) / dt;  // independent of Velocity
      EXPECT_TRUE((v.cwiseAbs().array() <= vmax.array() * (1 + 1e-6) + 1e-9).all()) << "t " << t;
      EXPECT_TRUE(((trajectory.Velocity(t) - v).cwiseAbs().array() <= amax.array() * dt + 1e-9).all());
      const Eigen::VectorXd a = (trajectory.Velocity(t) - previous_v) / dt;
      EXPECT_TRUE((a.cwiseAbs().array() <= amax.array() * (1 + 1e-6) + 1e-6).all()) << "t " << t;
      previous_v = trajectory.Velocity(t);
    }
  }
}

TEST(TrajectoryTest, OneJointMovesInTheTimeATrapezoidTakes) {
  // D = 2 at v = 1, a = 2: 0.5 s up to speed (0.25 each way), 1.5 at full speed: 2.5 s. D = 0.5 at a = 2 never
  // reaches v = 1: a triangle of 2 sqrt(D / a) = 1 s.
  EXPECT_NEAR(Trajectory({Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 2.0)},
                         Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 2.0)).duration(), 2.5, 1e-12);
  const Trajectory triangle({Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.5)},
                            Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_NEAR(triangle.duration(), 1.0, 1e-12);
  EXPECT_NEAR(triangle.Position(0.5)[0], 0.25, 1e-12);
  EXPECT_NEAR(triangle.Velocity(0.5)[0], 1.0, 1e-12);
  // Two joints: the slower one sets the pace, and both arrive together.
  const Trajectory pair({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)}, Eigen::Vector2d(1, 0.5), Eigen::Vector2d(10, 10));
  EXPECT_NEAR(pair.duration(), 1.0 / 0.5 + 0.5 / 10, 1e-12);
  EXPECT_THROW(Trajectory({}, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)), std::invalid_argument);
  EXPECT_THROW(Trajectory({Eigen::VectorXd::Zero(1)}, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)), std::invalid_argument);
  EXPECT_THROW(Trajectory({Eigen::VectorXd::Zero(2)}, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)), std::invalid_argument);
}

}  // namespace
}  // namespace rummage
