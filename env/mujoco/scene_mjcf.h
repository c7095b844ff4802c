// MJCF text for a domain (the same description the shelf world uses): cupboards with high sides and a front
// opening, standing in a row, holding the domain's objects, with one camera looking into each cupboard.
//
// World frame: container c's interior starts at (x_c, 0, kInteriorFloorHeight) and extends along +x (width),
// +y (depth, the opening at y = 0 faces -y) and +z, so container-frame coordinates are world coordinates minus
// that origin. Bodies and geoms are named object_<id>, cupboards cupboard_<c>, cameras look_<c>.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "env/domain.h"
#include "inference/catalog.h"

namespace rummage {

constexpr double kInteriorFloorHeight = 1.30;  // wall cupboards at about the PR2's eye level (1.46 m)
constexpr double kWallThickness = 0.02;
constexpr double kCupboardGap = 0.30;          // between neighbouring cupboards
constexpr double kClearance = 0.001;           // objects' geoms are this much narrower than their domain boxes

struct SceneLayout {
  std::vector<Eigen::Vector3d> container_origins;  // world position of each container's interior corner
};

SceneLayout LayoutScene(const Domain& domain);

// offscreen_width/height size the offscreen buffer; density in kg/m^3 gives plausible masses. robot_mjcf, if
// given (UrdfToMjcf's output), adds the robot: its bodies and actuators, with its geoms kept out of collisions
// (it is placed kinematically until the arm motion issue).
std::string DomainToMjcf(const Domain& domain, const Catalog& catalog, int offscreen_width = 640,
                         int offscreen_height = 480, double density = 400.0, const std::string& robot_mjcf = "");

}  // namespace rummage
