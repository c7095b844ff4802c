// A robot's URDF read with urdfdom, checked so that nothing urdfdom lets through reaches its users: the MuJoCo
// converter (env/mujoco/urdf_to_mjcf.h) and arm planning (env/motion/arm_chain.h) read the same checked model.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>  // urdf::ModelInterfaceSharedPtr

#include <cstddef>
#include <string>

namespace rummage {

// Documented limit (docs/formats.md): a URDF with more links is refused before it is parsed.
constexpr size_t kMaxUrdfLinks = 500;

// Throws InputError naming the file (path) and the field on anything malformed: unparsable XML, anything urdfdom
// warns about, joints that do not form a tree, more than kMaxUrdfLinks links, non-finite numbers. Thread-safe.
urdf::ModelInterfaceSharedPtr ParseCheckedUrdf(const std::string& text, const std::string& path);
urdf::ModelInterfaceSharedPtr LoadCheckedUrdf(const std::string& path);

}  // namespace rummage
