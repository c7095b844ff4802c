#include "env/motion/grasps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rummage {
namespace {

// std::clamp, but the middle of the range when it is empty (a cupboard too small for the palm: the grasp is then
// refused by the collision check, not here).
double ClampOrMiddle(double v, double lo, double hi) { return lo <= hi ? std::clamp(v, lo, hi) : 0.5 * (lo + hi); }

}  // namespace

std::vector<Grasp> SideGrasps(const Box3& object, const Eigen::Vector3d& interior_min, const Eigen::Vector3d& interior_max,
                              double finger_gap) {
  const double width = object.max[0] - object.min[0], depth = object.max[1] - object.min[1];
  const double height = object.max[2] - object.min[2];
  const double cx = 0.5 * (object.min[0] + object.max[0]);
  std::vector<Grasp> grasps;
  const auto add = [&](bool straddle, double roll) {
    // The palm's half-extents across the opening and up, rolled or not.
    const bool rolled = roll != 0.0;
    const double half_across = 0.5 * (rolled ? kPalmThickness : kPalmWidth);
    const double half_up = 0.5 * (rolled ? kPalmWidth : kPalmThickness);
    // Keep the palm 5 mm off the floor and top boards.
    const double low = interior_min.z() + half_up + 0.005, high = interior_max.z() - half_up - 0.005;
    // Tool frame between the finger tips: straddling, 40 % of the way in (at most 4 cm), each finger's inner face
    // (5 mm from its middle) 4 mm off the object; else closed, 3 mm into the face so that the tips surely touch it.
    const double insert = straddle ? std::min(0.4 * depth, 0.04) : 0.003;
    const double opening = straddle ? 0.5 * width + 0.009 : 0.0;
    // Across the opening: the middle of the object, unless that puts the palm into a side wall; a face grasp may
    // then press anywhere on the face that keeps the finger tips (1.5 cm either side of the tool when rolled, 5 mm
    // otherwise) on it.
    double x = cx;
    if (!straddle) {
      const double clear = half_across + 0.006;
      x = ClampOrMiddle(cx, interior_min.x() + clear, interior_max.x() - clear);
      const double tips = rolled ? 0.015 : 0.005;
      x = ClampOrMiddle(x, object.min[0] + tips, object.max[0] - tips);
    }
    for (const double pitch : {0.0, 0.3, 0.6}) {
      for (const double fraction : {0.5, 0.7, 0.3, 0.85}) {
        for (const double yaw : {0.0, 0.25, -0.25}) {
          Grasp g;
          g.straddle = straddle;
          g.opening = opening;
          const double z = ClampOrMiddle(object.min[2] + fraction * height, low, high);
          g.grasp.position = Eigen::Vector3d(x, object.min[1] + insert, z);
          // Tool x along +y (into the cupboard), then turned about z by yaw, tilted down by pitch about its y, and
          // rolled about its x.
          g.grasp.rotation = (Eigen::AngleAxisd(M_PI / 2 + yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
          g.pregrasp.rotation = g.grasp.rotation;
          g.pregrasp.position = g.grasp.position - kApproachDistance * g.grasp.rotation.col(0);
          grasps.push_back(g);
        }
      }
    }
  };
  // Straddles first where the object fits between the open fingers (they need room beside it), then face grasps
  // with the palm flat, then with it on edge: narrower across, for objects against a wall or between neighbours
  // that the flat palm and the forearm behind it do not pass.
  if (width < finger_gap - 0.01) add(true, 0.0);
  add(false, 0.0);
  add(false, M_PI / 2);
  return grasps;
}

}  // namespace rummage
