// Collision-free paths for one arm in its joint space, with OMPL (design card): the space is the box of the arm's
// joint limits (env/motion/arm_chain.h), validity is whatever the caller says a configuration is (the MuJoCo
// world checks its live scene, env/mujoco/manipulation/arm_collision.h), the planner is any of OMPL's geometric
// planners chosen by name (RRTConnect by default) with its parameters checked against what it declares, and the
// path found is simplified by OMPL's PathSimplifier (shortcuts and vertex reduction; no B-spline smoothing).
//
// Determinism: every plan seeds its own state samplers and its simplifier from the seed it is given, and OMPL's
// solve ends when it has spent its work budget (work_limit validity checks), not after so many seconds, so
// RRTConnect (whose only randomness is its sampler) gives the same path for the same seed, start, goal and
// validity, whatever ran before and however busy the machine is. The time limit is only a guard, far above what the
// work budget takes; a solve it stops says so (PlanResult::time_guard_hit), because its outcome then depends on the
// machine's speed. Other planners may also draw from OMPL's process-wide generator (RRT's goal bias, random
// projections), so their paths may depend on what ran before.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/options.h"
#include "env/motion/arm_chain.h"

namespace rummage {

struct PlannerSettings {
  std::string planner = "rrtconnect";          // PlannerNames()
  std::map<std::string, std::string> params;   // OMPL's parameter names, e.g. {"range", "0.3"}
  // OMPL's solve of one path ends after this many validity checks (planning work, counted the same on any machine),
  // or when it has a solution. 20000 of the PR2 arm's checks take about 0.57 s here (28 us each, BM_ArmCollisionCheck):
  // what the 0.5 s limit before it allowed. Solved arm paths took a median of 543 checks, at most 17026
  // (BM_ArmPlanRemovals/4).
  int work_limit = 20000;
  // A wall-clock guard on the solve, in seconds, far above what work_limit takes (the simplifier is not limited).
  double time_limit = 10.0;
  // Straight segments are checked every resolution * (the space's longest extent): OMPL's validity checking
  // resolution. 0.005 of the PR2 arm's box is about 0.04 rad.
  double resolution = 0.005;
  bool simplify = true;
  // The first bad setting, keyed as this struct names it: "planner", "work_limit", "time_limit", "resolution", or
  // "params.<name>" (PlannerParamsProblem). None: a JointSpacePlanner takes these settings.
  std::optional<OptionProblem> Problem() const;
};

// Why `planner` names no planner (listing the known ones); none when it names one.
std::optional<std::string> UnknownPlannerProblem(const std::string& planner);
// The first of settings.params that the planner (a known one) does not declare, or whose value it refuses, keyed by
// the parameter's name. OMPL's own parameter declarations decide, asked of the planner type alone: a planner
// declares its parameters whatever it plans in, so no arm, URDF or validity check is needed.
std::optional<OptionProblem> PlannerParamsProblem(const PlannerSettings& settings);

// How a plan ended (OMPL's PlannerStatus, reduced to what a caller acts on).
// kWorkLimit: the work budget spent without a path; kTimeout: the wall-clock guard stopped the solve first.
enum class PlanStatus { kSolved, kInvalidStart, kInvalidGoal, kWorkLimit, kTimeout };
// "solved", "invalid_start", "invalid_goal", "work_limit", "timeout"
const char* PlanStatusName(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kWorkLimit;
  std::vector<Eigen::VectorXd> waypoints;  // start, ..., goal; straight segments between them are valid
  double planning_seconds = 0.0;           // OMPL's solve
  double simplify_seconds = 0.0;
  long validity_checks = 0;                // calls of the validity function, simplification included
  long solve_checks = 0;                   // of which OMPL's solve made (what work_limit bounds)
  bool time_guard_hit = false;             // the wall-clock guard, not the work budget, ended the solve
  bool ok() const { return status == PlanStatus::kSolved; }
};

using StateValidity = std::function<bool(const Eigen::VectorXd& q)>;

class JointSpacePlanner {
 public:
  // Throws InputError(source, "planner" or "params.<name>", ...) for an unknown planner, an unknown parameter or a
  // value the planner refuses; source names where the settings came from (a suite file).
  JointSpacePlanner(ArmChain chain, StateValidity valid, PlannerSettings settings, const std::string& source);
  ~JointSpacePlanner();
  JointSpacePlanner(const JointSpacePlanner&) = delete;
  JointSpacePlanner& operator=(const JointSpacePlanner&) = delete;

  // Start and goal must be within the chain's limits (std::invalid_argument otherwise: a caller's bug).
  PlanResult Plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, uint64_t seed);
  // Whether the straight joint-space segment a -> b is valid, checked at the settings' resolution (both ends
  // included). Counts into validity_checks().
  bool SegmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  long validity_checks() const;
  const ArmChain& chain() const;
  const PlannerSettings& settings() const;

  // Lower-case names of the OMPL geometric planners offered.
  static std::vector<std::string> PlannerNames();
  // What planner `name` declares, parameter -> its default value (OMPL's ParamSet). Throws InputError for an
  // unknown name.
  static std::map<std::string, std::string> PlannerParams(const std::string& name);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rummage
