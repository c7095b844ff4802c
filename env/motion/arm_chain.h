// One arm of a robot as the planners see it: the movable joints on the path from a root link out to a tip link of
// the robot's URDF (read with urdfdom, env/motion/urdf_model.h), with their position and velocity limits. It is the
// joint space the arm planner searches (env/motion/joint_space_planner.h); MuJoCo never enters here.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rummage {

struct ArmJoint {
  std::string name;
  double lower = 0.0, upper = 0.0;  // radians or metres
  double max_velocity = 0.0;        // the URDF's <limit velocity>, per second
  // A continuous joint has no limits; the planner's space is a box, so it gets [-pi, pi], which holds every
  // orientation of the joint (paths do not wrap around).
  bool continuous = false;
};

struct ArmChain {
  std::string root_link, tip_link;
  std::vector<ArmJoint> joints;  // from the root outwards

  int dof() const { return static_cast<int>(joints.size()); }
  Eigen::VectorXd Lower() const;
  Eigen::VectorXd Upper() const;
  Eigen::VectorXd MaxVelocity() const;
  // Each value clamped into its joint's range.
  Eigen::VectorXd Clamp(const Eigen::VectorXd& q) const;
  bool WithinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
};

// The chain of urdf_path from root_link to tip_link. Throws InputError naming the file and the field: unknown
// links, a tip not below the root, a joint without limits (or with a non-positive velocity limit), a chain with no
// movable joint, plus everything LoadCheckedUrdf refuses.
ArmChain ReadArmChain(const std::string& urdf_path, const std::string& root_link, const std::string& tip_link);

}  // namespace rummage
