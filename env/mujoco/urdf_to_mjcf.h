// URDF -> MJCF for simulation: the robot is described once, as URDF (parsed with urdfdom); a small side file adds
// what MJCF needs beyond it (planar base joints, position actuators, the head camera, the offscreen buffer), so a
// user can bring another robot's URDF.
#pragma once

#include <string>

#include "env/motion/urdf_model.h"  // kMaxUrdfLinks

namespace rummage {

// urdf_path: the robot; extras_path: the side file (docs/formats.md). Returns the MJCF text. Throws InputError
// naming the file and field on anything malformed (unparsable URDF, anything urdfdom warns about, non-finite
// numbers, unknown joint type or link, bad extras). Thread-safe.
std::string UrdfToMjcf(const std::string& urdf_path, const std::string& extras_path);

}  // namespace rummage
