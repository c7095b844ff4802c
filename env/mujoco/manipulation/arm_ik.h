// Inverse kinematics of one arm by damped least squares on MuJoCo's Jacobians of its tool body: position and
// orientation together, joint limits enforced by clamping after every step, restarted from several seeds.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "env/motion/tool_pose.h"
#include "env/mujoco/manipulation/arm_model.h"

namespace rummage {

struct IkSettings {
  int iterations = 100;             // per seed
  double damping = 0.05;            // lambda of (J^T J + lambda^2 I)^-1 J^T
  double position_tolerance = 1e-3; // metres
  double angle_tolerance = 0.01;    // radians
  double max_step = 0.2;            // radians per joint per iteration
  int stall_iterations = 15;        // a seed is given up after this many iterations without 1 % less error
  // The arm's redundancy: a solution that accept refuses (e.g. the forearm on a cupboard's floor board) slides
  // through the null space of the tool's pose, raising raise_body (e.g. the elbow) by up to slide_step radians per
  // joint per iteration, for up to slide_iterations iterations, accept asked again after each. -1 / 0: off.
  int raise_body = -1;
  int slide_iterations = 0;
  double slide_step = 0.05;
};

struct IkResult {
  bool ok = false;
  Eigen::VectorXd q;
  double position_error = 0.0, angle_error = 0.0;  // of q, the best found if not ok
  int refused = 0;  // solutions that reached the goal but that accept refused (e.g. colliding)
};

// Solves in the scratch data d (whose other joints stay where they are), trying the seeds in order; a solution
// must also pass accept (e.g. a collision check) when given. d's arm is left at the returned q.
IkResult SolveIk(const mjModel* m, mjData* d, const ArmInModel& arm, const ToolPose& goal,
                 const std::vector<Eigen::VectorXd>& seeds, const IkSettings& settings = {},
                 const std::function<bool(const Eigen::VectorXd&)>& accept = nullptr);

// The tool's pose in d after mj_kinematics.
ToolPose ToolPoseIn(const mjData* d, const ArmInModel& arm);

}  // namespace rummage
