// The pr2-arm removal (removal "pr2-arm"): the plan is ArmManipulator's; this carries it out with the physics
// running, and charges every action the seconds the robot moves.
//
// How the robot moves: its joints follow the planned, time-parameterised motion exactly (every physics step starts
// with the robot's qpos and qvel where the motion has them), as an ideally position-controlled robot would. The
// objects are dynamic: whatever the arm, the hand or the held object touches reacts, and the disturbance is measured
// as for scripted removals. (A servo-tracked arm was tried first: under its own weight the PR2's torso servo sagged
// by 0.6 m, and its tracking error would leave the checked path; session 7's note.)
//
// How the object is held: a rigid hold switched on when the gripper reaches its grasp pose. From then on the object's
// free joint follows the tool frame at the pose it had relative to it at contact, with the matching velocities, and
// its contacts with the robot are off (the fingers rest on it), while it still collides with everything else. Face
// grasps (objects standing 1 mm from their neighbours cannot be reached round) give friction nothing to hold, so a
// hold that does not rely on friction is the only one that carries them.
//
// Failures are refusals and the world is put back as it was: the object was pushed more than kGraspSlip away while
// the gripper approached (kDropped: the hold would close on nothing), or the arm, the hand or the held object went
// more than kFixedPenetration into a cupboard or the side table (kArmCollision). No IK and no path are the plan's
// refusals (kNoIk, kNoPath), found before anything moves.
//
// What is not simulated, and charged as time: the base's drives (to where it stands, from the cupboard to the side
// table and back, to where it looks), at kBaseSpeed; the torso and the head at their URDF velocity limits (RobotRig).
// Putting the object down on the side table is as for scripted removals.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/remover.h"
#include "env/mujoco/robot_rig.h"
#include "env/mujoco/scene_physics.h"

namespace rummage {

// The warning kind (StepInfo::physics_warnings, so the record and the report count it with the world's other
// warnings) of arm paths that the planner's wall-clock guard stopped before their work budget ran out.
inline constexpr char kArmTimeGuardWarning[] = "arm_planning_time_guard";

class ArmRemover final : public Remover {
 public:
  // From here on the robot's geoms collide (with everything but the floor plane and the robot itself). Throws
  // InputError on bad arm options or a robot without the arms.
  ArmRemover(ScenePhysics& physics, RobotRig& rig, const MujocoWorldOptions& options);

  void Reset(uint64_t seed) override;
  // The base's drive, the torso and the head from where the last action left the robot.
  double LookCost(int c) const override;
  // motion_s: the look's cost; physics_warnings: kArmTimeGuardWarning of plans made since the last step.
  void Looked(int c, StepInfo* info) override;
  // The drive to where it stands, the planned arm motions, the retreat, the carry to the side table and back, and
  // the drive to look again. The plan is made here if needed and kept for Remove until a removal changes the
  // scene; an object the arm cannot take out costs +infinity; a removed one 0.
  double Cost(int o) const override;
  // Plans (or takes the cached plan) and carries it out; info gets motion_s, arm_planning_s,
  // extras.arm_cost_estimate_s and, for plans the wall-clock guard cut short, physics_warnings[kArmTimeGuardWarning]. Refusals: kNoIk, kNoPath (the plan's), kDropped, kArmCollision (carrying it out).
  bool Remove(int o, StepResult* result) override;

  // The plan Remove would carry out for object o (a seen, not removed object), made now if the scene changed.
  const RemovalPlan& Plan(int o) const { return CachedPlanFor(o).plan; }
  int MovingHandBody() const override { return active_arm_ != nullptr ? active_arm_->arm->arm().tool_body : -1; }

 private:
  // Each arm (ArmSides() order) with the robot joint index of each of its joints and fingers (robot_qpos_ order).
  struct ArmDrive {
    std::unique_ptr<ArmManipulator> arm;
    std::vector<size_t> joints, fingers;
  };
  struct CachedPlan {
    int scene = -1;  // NumRemoved() when it was made
    RemovalPlan plan;
    // Once carrying the plan out failed: how (kDropped, kArmCollision). The same scene gives the same plan and the
    // same failure, so asking again is refused at once.
    Refusal executed = Refusal::kNone;
    std::string executed_why;
    Eigen::Vector3d object_at = Eigen::Vector3d::Zero();  // where the object stood (world frame)
  };

  const CachedPlan& CachedPlanFor(int o) const;  // planned for the scene as it stands, at most once per scene
  const ArmDrive& ArmFor(const RemovalPlan& plan) const;  // the arm that made the plan
  // What carrying out `plan` takes, in seconds, from where the robot stands now to looking into o's cupboard again:
  // the planned (simulated) motions plus ArmDrivingSeconds, the moves that are charged but not simulated.
  double ArmRemovalSeconds(int o, const RemovalPlan& plan) const;
  double ArmDrivingSeconds(int o, const RemovalPlan& plan) const;
  // Carries out object o's plan. On a failure (kDropped, kArmCollision) the world is put back as it was and *why
  // says what happened.
  Refusal Execute(int o, const RemovalPlan& plan, std::string* why, double* disturbance);
  // Runs the arm along t (the robot driven, the physics stepping); false and *why when it hits something fixed.
  bool RunArm(const Trajectory& t, std::string* why);
  bool ArmHitsFixed(std::string* why) const;
  void DriveRobot();  // before every physics step of a removal: the robot's joints where the motion has them
  // The object moving with the tool from now on (-1: none), its contacts with the robot off.
  void Carry(int o);

  ScenePhysics& physics_;
  RobotRig& rig_;
  RobotTravel travel_;  // where each look stands, and what the robot's moves take
  double settle_seconds_;
  MjModelPtr robot_alone_;  // the robot without the scene, for the arms' IK (RobotKinematicsMjcf)
  uint64_t seed_ = 0;
  std::vector<ArmDrive> arms_;
  const ArmDrive* active_arm_ = nullptr;     // the one moving, during a removal
  mutable std::map<int, CachedPlan> plans_;  // by object
  mutable double arm_planning_pending_ = 0.0;  // planning seconds not yet reported by a step
  mutable int time_guard_pending_ = 0;         // RemovalPlan::time_guard_hits not yet reported by a step
  RobotPlacement robot_at_;                    // where the last action left the robot
  std::vector<int> robot_qpos_, robot_dof_;  // every robot joint (all joints but the objects' free ones)
  std::vector<int> robot_actuator_;          // by robot joint: its position servo, or -1
  size_t base_x_drive_index_ = 0, base_y_drive_index_ = 0;
  std::vector<uint8_t> robot_geom_;          // by geom
  std::vector<double> drive_qpos_, drive_qvel_;  // by robot joint, while a removal drives the robot
  int carried_ = -1;
  Eigen::Vector3d carried_pos_ = Eigen::Vector3d::Zero();  // in the tool frame
  Eigen::Vector4d carried_quat_ = Eigen::Vector4d(1, 0, 0, 0);
  MjDataPtr undo_;  // the state before a removal, put back if it fails
};

}  // namespace rummage
