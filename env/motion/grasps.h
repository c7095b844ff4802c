// Where the gripper may take an object standing in a cupboard: side grasps through the opening. The tool points
// into the cupboard (+y), level or tilted down (to keep the forearm clear of the floor board), square to the
// opening or turned a little, at a few heights of the object, the palm flat or (face grasps) on edge. An object
// narrower than the open fingers may be straddled, the fingers opened just wide enough and their tips a few
// centimetres past its front face, where its neighbours leave room; any object may be taken by its front face, the
// closed finger tips on it (objects stand side by side, 1 mm apart, so fingers cannot reach round them), which only
// a hold that does not rely on friction can carry (the world's execution holds it rigidly from contact on,
// env/mujoco/arm_removal.cc).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/box.h"
#include "env/motion/tool_pose.h"

namespace rummage {

struct Grasp {
  ToolPose grasp;      // the tool frame (between the finger tips) when it holds the object
  ToolPose pregrasp;   // kApproachDistance back along the tool's x axis: the approach starts here
  bool straddle = false;  // the fingers close on the object's sides; otherwise they stay closed on its face
  double opening = 0.0;   // each finger's distance from the middle on the approach (0: closed)
};

constexpr double kApproachDistance = 0.08;  // metres
// The PR2's palm (r_wrist_roll_link's box): kPalmWidth along the fingers' opening, kPalmThickness across it.
constexpr double kPalmWidth = 0.09, kPalmThickness = 0.05;

// object: the object's box now, world frame; interior_min/max: its cupboard's interior, world frame. finger_gap:
// how far apart the fingers' inner faces are when fully open. Ordered from the preferred grasp (level, square, at
// mid-height) outwards.
std::vector<Grasp> SideGrasps(const Box3& object, const Eigen::Vector3d& interior_min, const Eigen::Vector3d& interior_max,
                              double finger_gap);

}  // namespace rummage
