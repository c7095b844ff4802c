// Plans the PR2's removal of one object with one arm: where the base stands, the grasp (grasps.h), IK for it
// (arm_ik.h), the approach along a straight line to it, the lift, the retreat out of the opening (the base backs
// up, the arm holding the object still), and OMPL paths between the tucked arm and the approach (joint_space_planner.h), every
// configuration and segment checked against the live scene (arm_collision.h). Execution is the world's
// (MujocoWorld, removal "pr2-arm").
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/box.h"
#include "env/mujoco/container_frame.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/manipulation/arm_collision.h"
#include "env/mujoco/manipulation/arm_ik.h"
#include "env/motion/grasps.h"
#include "env/world.h"
#include "env/motion/joint_space_planner.h"
#include "env/motion/trajectory.h"

namespace rummage {

struct ArmOptions {
  std::string urdf;             // the robot's URDF: the arm's chain and limits
  std::string side = "r";       // "r" or "l": the PR2's joints from torso_lift_link out to <side>_gripper_tool_frame
  PlannerSettings planner;
  // Joint accelerations (rad/s^2, m/s^2) for the time parameterisation: the URDF states velocity limits only.
  double max_acceleration = 2.0;
  double clearance = 0.005;     // metres kept between the moving arm (and what it holds) and everything else
  std::string source = "arm";   // where the options came from, for errors
  // The first bad option, keyed as this struct names it ("side", "max_acceleration", "clearance", "planner.<key>").
  std::optional<OptionProblem> Problem() const;
};

// Where the robot stands for a removal: base position and heading, torso height.
struct StandPose {
  double x = 0.0, y = 0.0, yaw = 0.0, torso = 0.0;
  // Moved `distance` metres along the unit (x, y) direction `along`, heading and torso kept.
  StandPose Moved(const Eigen::Vector2d& along, double distance) const {
    return {x + distance * along.x(), y + distance * along.y(), yaw, torso};
  }
};

// How planning one removal ended. The world turns a failure into its Refusal (MujocoWorld::ArmRemovalStep).
enum class RemovalPlanStatus {
  kNotPlanned,  // what a plan starts as, and what it stays with no arm to plan with: never reads as planned
  kPlanned,
  kNoIk,        // no grasp both reachable and collision-free
  kNoPath,      // a grasp, but no OMPL path from the tucked arm to it, or from it back
};

struct RemovalPlan {
  RemovalPlanStatus status = RemovalPlanStatus::kNotPlanned;
  std::string why;  // why it failed, for people
  std::string side;  // the arm's, "r" or "l"
  StandPose stand;
  Grasp grasp;
  // Joint waypoints: tucked -> pregrasp (OMPL), pregrasp -> grasp (a straight tool line), grasp -> lifted (straight
  // up, holding the object).
  std::vector<Eigen::VectorXd> to_pregrasp, approach, lift;
  // Then the base backs up this far (metres) along retreat_direction (out of the opening: the cupboard frame's -y
  // in the world), the arm held still, until the object is 3 cm out of the opening.
  double base_retreat = 0.0;
  Eigen::Vector2d retreat_direction = Eigen::Vector2d(0.0, -1.0);
  // Once the object is put down, the arm goes from lift.back() to the tucked arm (OMPL), the base still backed up.
  std::vector<Eigen::VectorXd> to_home;
  double planning_seconds = 0.0;  // wall time, all of it (IK, checks, OMPL)
  // OMPL solves that the wall-clock guard stopped before their work budget ran out (PlanResult::time_guard_hit):
  // the plan then depends on the machine's speed, and the trial's record says so.
  int time_guard_hits = 0;
  bool ok() const { return status == RemovalPlanStatus::kPlanned; }
  // Where the base is `distance` metres into the retreat.
  StandPose Behind(double distance) const { return stand.Moved(retreat_direction, distance); }
};

class ArmManipulator {
 public:
  // world: the compiled scene with the robot (its joints named as in the URDF, plus base_x, base_y, base_yaw).
  // robot_alone (optional, outliving the manipulator): the same robot compiled without the scene
  // (RobotKinematicsMjcf), on which IK runs: its kinematics are the scene's robot's to the last bit, without the
  // scene's objects, which were most of every IK iteration's kinematics. Without it IK runs on the scene; plans are the
  // same either way. Throws InputError naming options.source on bad options or a robot without the arm.
  ArmManipulator(const mjModel* world, const ArmOptions& options, const mjModel* robot_alone = nullptr);

  const ArmInModel& arm() const { return checker_.arm(); }
  const ArmOptions& options() const { return options_; }
  // The tucked arm every removal starts and ends in (the pose looks use).
  const Eigen::VectorXd& home() const { return home_; }
  ArmCollisionChecker& checker() { return checker_; }
  JointSpacePlanner& planner() { return *planner_; }

  // Plans taking object `body` out of its cupboard in the scene `world` shows: box is where the object stands now
  // and interior the cupboard's size, both in the cupboard's frame, placed in the world by `frame`. Deterministic
  // in seed.
  RemovalPlan PlanRemoval(const mjData* world, int body, const Box3& box, const ContainerFrame& frame,
                          const std::array<double, 3>& interior, uint64_t seed);
  // An OMPL path for the arm with the robot standing at `stand` in the scene `world` shows, holding nothing.
  PlanResult PlanPath(const mjData* world, const StandPose& stand, const Eigen::VectorXd& from,
                      const Eigen::VectorXd& to, uint64_t seed);
  // The time-parameterised trajectory through waypoints (the URDF's velocity limits, options' acceleration).
  Trajectory Timed(const std::vector<Eigen::VectorXd>& waypoints) const;
  // Poses the robot for a removal in d: its base, torso and head (kRemovalHeadPan/Tilt) (qpos; with ctrl, the
  // servos' targets too).
  void SetStand(mjData* d, const StandPose& stand, bool ctrl = false) const;
  // The gripper: each finger `opening` from the middle (0: closed, arm().finger_open: open). A plan's grasp is
  // checked open when it straddles the object, closed otherwise.
  void SetFingers(mjData* d, double opening, bool ctrl = false) const;

 private:
  // Straight tool line from q (at its tool pose) to `to`, by IK in `steps` steps, each segment checked; empty if
  // IK or a check fails.
  std::vector<Eigen::VectorXd> Line(const Eigen::VectorXd& q, const ToolPose& to, int steps);
  // Where to stand for an object whose box (the cupboard's frame) is `box`, placed in the world by `frame`.
  std::vector<StandPose> Stands(const Box3& box, const ContainerFrame& frame) const;
  std::vector<Eigen::VectorXd> IkSeeds(uint64_t seed) const;
  // SolveIk for the arm in the scene the checks see (accept, if given, checks there), on the robot-alone model when
  // there is one (its robot's joints first set as the checks' scene has them). Either way the checks' scene is left
  // as a solve on it leaves it: the arm at the solve's last configuration, posed.
  IkResult Ik(const ToolPose& goal, const std::vector<Eigen::VectorXd>& seeds, IkSettings settings,
              const std::function<bool(const Eigen::VectorXd&)>& accept = {});

  // The scene the checks see, as one value, set whole: the world's poses, the robot standing at `stand`, its
  // gripper open by `opening` (none: as the world has it), and, when `focus` is given, what the arm cannot reach from
  // there plus that margin left out of the checks (ArmCollisionChecker::Focus; none: the last focus kept). What the
  // checks count goes back to the arm alone (CheckContacts{}).
  struct CheckScene {
    const mjData* world = nullptr;
    StandPose stand;
    std::optional<double> opening, focus;
  };
  void SetCheckScene(const CheckScene& scene);

  // PlanRemoval's stages, in order. Each says what its checks count (CheckContacts: what is touched, what is held),
  // but RetreatClear, which carries what Lift took hold of; StandFits and Paths set the scene the checks see
  // (SetCheckScene). A stage that fails moves on to the next grasp (or stand); the tally words
  // the refusal.
  struct RemovalTally;
  struct RemovalInputs;
  std::vector<Grasp> GraspsInWorld(const Box3& box, const ContainerFrame& frame,
                                   const std::array<double, 3>& interior) const;
  bool StandFits(const RemovalInputs& in, const StandPose& stand);  // the tucked arm fits there
  std::optional<Eigen::VectorXd> GraspIk(const RemovalInputs& in, const Grasp& g, RemovalTally* tally);
  std::optional<Eigen::VectorXd> PregraspIk(const Grasp& g, const Eigen::VectorXd& at_grasp);
  std::vector<Eigen::VectorXd> Approach(const RemovalInputs& in, const Grasp& g, const Eigen::VectorXd& at_pregrasp);
  std::vector<Eigen::VectorXd> Lift(const RemovalInputs& in, const Eigen::VectorXd& at_grasp);  // holding it
  bool RetreatClear(const RemovalInputs& in, const StandPose& stand, const Eigen::VectorXd& lifted);
  // The OMPL paths tucked -> pregrasp and lifted -> tucked; fills plan (planned, or kNoPath with why).
  bool Paths(const RemovalInputs& in, const StandPose& stand, const Grasp& g, const Eigen::VectorXd& at_pregrasp,
             const Eigen::VectorXd& lifted, RemovalPlan* plan);

  ArmOptions options_;
  ArmCollisionChecker checker_;
  std::unique_ptr<JointSpacePlanner> planner_;
  Eigen::VectorXd home_;
  int base_x_ = -1, base_y_ = -1, base_yaw_ = -1, torso_ = -1;  // joint ids
  int head_pan_ = -1, head_tilt_ = -1;                           // joint ids; -1 for a robot without them
  double torso_max_ = 0.0;
  double finger_gap_ = 0.0;
  int elbow_body_ = -1;  // raised through the arm's redundancy when a grasp's first IK solution collides
  // The robot-alone model's state: its data, the arm bound in it, each of its joints' qpos address there and in the
  // checks' scene, and the bodies IK names (the elbow) by their ids there.
  struct RobotAlone {
    const mjModel* model = nullptr;
    MjDataPtr data;
    ArmInModel arm;
    std::vector<std::pair<int, int>> qpos;  // (robot-alone address, scene address)
    int elbow_body = -1;
  };
  std::optional<RobotAlone> alone_;
};

// Plans with the first of `arms` that can (e.g. the right arm, then the left where the right has no plan). Refused
// by all: the first arm's refusal, its text naming every arm's reason when there are several; no arms: kNotPlanned. *planning_seconds
// (optional) gets all the arms' planning time; the plan's time_guard_hits counts every arm's.
RemovalPlan PlanRemovalWithFirstArm(const std::vector<ArmManipulator*>& arms, const mjData* world, int body,
                                    const Box3& box, const ContainerFrame& frame, const std::array<double, 3>& interior,
                                    uint64_t seed, double* planning_seconds = nullptr);

}  // namespace rummage
