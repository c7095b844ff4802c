#include "env/mujoco/manipulation/grasps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rummage {

std::vector<Grasp> SideGrasps(const Box3& object, const Eigen::Vector3d& interior_min, const Eigen::Vector3d& interior_max,
                              double finger_gap) {
  const double width = object.max[0] - object.min[0], depth = object.max[1] - object.min[1];
  const double height = object.max[2] - object.min[2];
  // The wrist and fingers are 5 cm high: keep the tool 3 cm off the floor board and the top board.
  const double low = interior_min.z() + 0.03, high = interior_max.z() - 0.03;
  std::vector<Grasp> grasps;
  const auto add = [&](bool straddle) {
    // Tool frame between the finger tips: straddling, 40 % of the way in (at most 4 cm), each finger's inner face
    // (5 mm from its middle) 4 mm off the object; else closed, 3 mm into the face so that the tips surely touch it.
    const double insert = straddle ? std::min(0.4 * depth, 0.04) : 0.003;
    const double opening = straddle ? 0.5 * width + 0.009 : 0.0;
    for (const double pitch : {0.0, 0.3, 0.6}) {
      for (const double fraction : {0.5, 0.7, 0.3}) {
        for (const double yaw : {0.0, 0.25, -0.25}) {
          Grasp g;
          g.straddle = straddle;
          g.opening = opening;
          const double z = std::clamp(object.min[2] + fraction * height, low, high);
          g.grasp.position = Eigen::Vector3d(0.5 * (object.min[0] + object.max[0]), object.min[1] + insert, z);
          // Tool x along +y (into the cupboard), then turned about z by yaw and tilted down by pitch about its y.
          g.grasp.rotation = (Eigen::AngleAxisd(M_PI / 2 + yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())).toRotationMatrix();
          g.pregrasp.rotation = g.grasp.rotation;
          g.pregrasp.position = g.grasp.position - kApproachDistance * g.grasp.rotation.col(0);
          grasps.push_back(g);
        }
      }
    }
  };
  // Straddles first where the object fits between the open fingers (they need room beside it), then face grasps.
  if (width < finger_gap - 0.01) add(true);
  add(false);
  return grasps;
}

}  // namespace rummage
