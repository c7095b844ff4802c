// Container frames: the frame observations, domains and the belief use, placed in the world.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "core/box.h"

namespace rummage {

// Where a container's interior frame sits in the world: its corner at `origin`, turned about z by quarter_turns
// quarter turns counter-clockwise (0: the opening faces -y). Quarter turns keep every box axis-aligned in both
// frames, and the maps are exact (no trigonometry).
struct ContainerFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  int quarter_turns = 0;  // 0..3

  Eigen::Vector3d ToWorld(const Eigen::Vector3d& local) const { return origin + DirectionToWorld(local); }
  Eigen::Vector3d ToLocal(const Eigen::Vector3d& world) const { return DirectionToLocal(world - origin); }
  Eigen::Vector3d DirectionToWorld(const Eigen::Vector3d& local) const;
  Eigen::Vector3d DirectionToLocal(const Eigen::Vector3d& world) const;
  Eigen::Matrix3d Rotation() const;  // DirectionToWorld as a matrix
  Box3 BoxToWorld(const Box3& local) const;
  Box3 BoxToLocal(const Box3& world) const;
  // The heading (radians about z) of the frame's +y: into the cupboard, where a robot looking in faces.
  double InwardHeading() const { return M_PI / 2 + quarter_turns * (M_PI / 2); }
};

}  // namespace rummage
