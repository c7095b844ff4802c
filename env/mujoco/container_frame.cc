#include "env/mujoco/container_frame.h"

#include <algorithm>
#include <functional>

namespace rummage {

Eigen::Vector3d ContainerFrame::DirectionToWorld(const Eigen::Vector3d& v) const {
  switch (quarter_turns & 3) {
    case 1: return {-v.y(), v.x(), v.z()};
    case 2: return {-v.x(), -v.y(), v.z()};
    case 3: return {v.y(), -v.x(), v.z()};
    default: return v;
  }
}

Eigen::Vector3d ContainerFrame::DirectionToLocal(const Eigen::Vector3d& v) const {
  switch (quarter_turns & 3) {
    case 1: return {v.y(), -v.x(), v.z()};
    case 2: return {-v.x(), -v.y(), v.z()};
    case 3: return {-v.y(), v.x(), v.z()};
    default: return v;
  }
}

Eigen::Matrix3d ContainerFrame::Rotation() const {
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a) r.col(a) = DirectionToWorld(Eigen::Vector3d::Unit(a));
  return r;
}

namespace {

Box3 MapBox(const Box3& box, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map) {
  const Eigen::Vector3d a = map({box.min[0], box.min[1], box.min[2]}), b = map({box.max[0], box.max[1], box.max[2]});
  Box3 out;
  for (int k = 0; k < 3; ++k) {
    out.min[k] = std::min(a[k], b[k]);
    out.max[k] = std::max(a[k], b[k]);
  }
  return out;
}

}  // namespace

Box3 ContainerFrame::BoxToWorld(const Box3& local) const {
  return MapBox(local, [this](const Eigen::Vector3d& p) { return ToWorld(p); });
}

Box3 ContainerFrame::BoxToLocal(const Box3& world) const {
  return MapBox(world, [this](const Eigen::Vector3d& p) { return ToLocal(p); });
}

}  // namespace rummage
