#include "benchmark/video/removal_cameras.h"

#include <algorithm>
#include <cmath>

namespace rummage {

namespace {
constexpr double kDegrees = 180.0 / M_PI;
constexpr double kBesideAngle = 50.0 / kDegrees;  // from the opening's normal
constexpr double kAboveAngle = 35.0 / kDegrees;
constexpr double kReach = 0.8;  // in front of the opening: the robot's arm between its shoulder and the opening
}  // namespace

Eigen::Vector3d HeadAim(const RemovalFocus& focus) {
  if (!focus.hand) return focus.object;
  const Eigen::Vector3d to_hand = *focus.hand - focus.object;
  // Put down far away (on the side table): the hand, tucking. The object jumps there from the hand (it is carried to
  // the table off camera), so the aim moves by half the hand's small distance from it.
  if (!focus.object_inside && to_hand.norm() > 0.3) return *focus.hand;
  const double blend = std::clamp((0.6 - to_hand.norm()) / 0.3, 0.0, 1.0);
  return focus.object + 0.5 * blend * to_hand;
}

mjvCamera FreeCameraFrom(const mjModel* model, const Eigen::Vector3d& eye, const Eigen::Vector3d& at) {
  mjvCamera camera;
  mjv_defaultFreeCamera(model, &camera);
  const Eigen::Vector3d forward = at - eye;
  // MuJoCo puts a free camera at lookat - distance * (cos el cos az, cos el sin az, sin el), angles in degrees.
  camera.distance = std::max(forward.norm(), 1e-3);
  camera.azimuth = std::atan2(forward.y(), forward.x()) * kDegrees;
  camera.elevation = std::atan2(forward.z(), std::hypot(forward.x(), forward.y())) * kDegrees;
  for (int a = 0; a < 3; ++a) camera.lookat[a] = at[a];
  return camera;
}

mjvCamera HeadTowardsHand(const mjModel* model, const RemovalFocus& focus) {
  return FreeCameraFrom(model, *focus.eye, HeadAim(focus));
}

mjvCamera BesideOpening(const mjModel* model, const RemovalFocus& focus, double aspect) {
  const ContainerFrame& frame = focus.frame;
  const Eigen::Vector3d& interior = focus.interior;
  // The frame's opening is its y = 0 face, the interior behind it along +y; facing in, +x is to the right.
  const Eigen::Vector3d opening = frame.ToWorld(Eigen::Vector3d(0.5 * interior.x(), 0.0, 0.5 * interior.z()));
  const Eigen::Vector3d out = frame.DirectionToWorld(Eigen::Vector3d(0.0, -1.0, 0.0));
  const Eigen::Vector3d right = frame.DirectionToWorld(Eigen::Vector3d(1.0, 0.0, 0.0));
  double side = 1.0;
  if (focus.hand && focus.eye && (*focus.hand - *focus.eye).dot(right) < 0.0) side = -1.0;
  const Eigen::Vector3d at = opening + 0.5 * (kReach - interior.y()) * out;  // the middle of what must fit
  const Eigen::Vector3d level = std::cos(kBesideAngle) * out + side * std::sin(kBesideAngle) * right;
  const Eigen::Vector3d direction = std::cos(kAboveAngle) * level + std::sin(kAboveAngle) * Eigen::Vector3d::UnitZ();
  // What must fit: along the opening's normal, the cupboard's depth and the reach in front; across, its width; up,
  // its height and the arm above it. Seen from the side, the depth and the width both spread across the view.
  const double across = (interior.y() + kReach) * std::sin(kBesideAngle) + interior.x() * std::cos(kBesideAngle);
  const double up = interior.z() + 0.3;
  const double t = std::tan(0.5 * model->vis.global.fovy / kDegrees);
  const double distance = 1.6 * std::max(0.5 * across / (t * std::max(aspect, 0.1)), 0.5 * up / t);
  return FreeCameraFrom(model, at + distance * direction, at);
}

}  // namespace rummage
