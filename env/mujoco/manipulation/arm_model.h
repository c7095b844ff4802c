// Where one arm's URDF chain (env/motion/arm_chain.h) lives in a compiled MuJoCo scene: the qpos and qvel
// addresses and position actuators of its joints, its tool body, its fingers, and its bodies split into the
// shoulder (which sits against the torso by design) and the rest of the arm.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "env/motion/arm_chain.h"

namespace rummage {

struct ArmInModel {
  ArmChain chain;
  std::vector<int> qpos, dof, actuator;  // per chain joint
  int tool_body = -1;                    // the chain's tip link
  std::vector<int> finger_qpos, finger_actuator;  // the gripper's joints: movable joints below the last arm joint
  double finger_open = 0.0;                       // the fingers' upper limit (each finger's travel)
  // Bodies the arm moves: the shoulder's (the first `kShoulderJoints` joints' links, which touch the torso in every
  // pose) and all the others, out to the fingers.
  std::vector<int> shoulder_bodies, distal_bodies;
  std::vector<int> robot_bodies;  // every body of the robot, the arm's included

  // The arm's configuration in d.
  Eigen::VectorXd Get(const mjData* d) const;
  // Sets the arm's qpos (and, with ctrl, its servos' targets) in d.
  void Set(mjData* d, const Eigen::VectorXd& q, bool ctrl = false) const;
};

constexpr int kShoulderJoints = 3;
// The PR2's tucked arms, in which it looks and drives (MujocoWorld) and every arm removal starts and ends: the
// shoulder panned out to the side (left +, right -), the elbow folded.
constexpr double kTuckedShoulderPan = 1.8, kTuckedElbowFlex = -2.0;
// The head while an arm removal runs (planned and executed alike, so a plan does not depend on where the last look
// turned the head): straight ahead, tilted down towards the opening.
constexpr double kRemovalHeadPan = 0.0, kRemovalHeadTilt = 0.5;

// Throws InputError(source, "joint <name>" / "link <name>", ...) when a joint or link of the chain, or an actuator
// of a joint, is not in the model. robot_root: the robot's root body.
ArmInModel BindArm(const mjModel* m, ArmChain chain, const std::string& robot_root, const std::string& source);

}  // namespace rummage
