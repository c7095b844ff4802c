// Where a gripper's tool frame is: a position and a rotation in the world. The grasp candidates (grasps.h) and the
// arm's inverse kinematics (env/mujoco/manipulation/arm_ik.h) speak in it; it needs nothing but Eigen.
#pragma once

#include <Eigen/Core>

namespace rummage {

struct ToolPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: the tool's x, y, z axes in the world
};

}  // namespace rummage
