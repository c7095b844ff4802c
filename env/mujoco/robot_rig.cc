#include "env/mujoco/robot_rig.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "env/motion/urdf_model.h"
#include "env/mujoco/manipulation/arm_model.h"
#include "env/mujoco/perception.h"

namespace rummage {
namespace {

// Looking into a low shelf: how much farther back than strictly needed the robot stands, and how far it may go.
constexpr double kViewMargin = 0.05, kMaxStandOff = 3.0;
constexpr double kHeadStart[2] = {0.0, 0.5};  // pan, tilt (radians) where the head solve starts

double JointValue(const mjModel* m, const mjData* d, const char* name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  return j < 0 ? 0.0 : d->qpos[m->jnt_qposadr[j]];
}

}  // namespace

RobotRig::RobotRig(ScenePhysics& physics, const MujocoWorldOptions& options)
    : physics_(physics), stand_off_(options.stand_off) {
  if (options.robot_urdf.empty()) return;
  camera_ = mj_name2id(physics_.model(), mjOBJ_CAMERA, options.robot_camera.c_str());
  if (camera_ < 0) {
    throw InputError(options.robot_extras, "camera.name", "no camera '" + options.robot_camera + "' on the robot");
  }
}

RobotTravel::RobotTravel(RobotRig& rig, const std::string& urdf_path, int containers) {
  const auto urdf = LoadCheckedUrdf(urdf_path);
  const auto speed = [&](const char* name, double* value) {
    const auto joint = urdf->getJoint(name);
    if (joint && joint->limits && joint->limits->velocity > 0.0) *value = joint->limits->velocity;
  };
  speed("torso_lift_joint", &torso_speed_);
  speed("head_pan_joint", &head_pan_speed_);
  speed("head_tilt_joint", &head_tilt_speed_);
  // PoseToLookAt's pose depends on the container alone.
  for (int c = 0; c < containers; ++c) {
    rig.PoseToLookAt(c);
    look_placements_.push_back(rig.PlacementNow());
  }
}

int RobotRig::PoseToLookAt(int c) {
  last_camera_ = ViewCamera(c);
  if (camera_ < 0) return c;
  mjModel* model = physics_.model();
  mjData* data = physics_.data();
  const auto set = [&](const std::string& joint, double value) { physics_.SetJoint(joint.c_str(), value); };
  const auto& in = physics_.domain().containers[static_cast<size_t>(c)].interior;
  const ContainerFrame& frame = physics_.frame(c);
  const Eigen::Vector3d target = frame.ToWorld(Eigen::Vector3d(in[0] / 2, in[1] / 2, in[2] / 2));
  // Base in front of the opening, facing it (the PR2's forward is +x: it turns to the frame's +y). Arms tucked.
  const auto stand = [&](double back) {
    const Eigen::Vector3d base = frame.ToWorld(Eigen::Vector3d(in[0] / 2, -stand_off_ - back, 0.0));
    set("base_x", base.x());
    set("base_y", base.y());
  };
  stand(0.0);
  set("base_yaw", frame.InwardHeading());
  for (const std::string side : {"l", "r"}) {
    const double s = side == "l" ? 1.0 : -1.0;
    set(side + "_shoulder_pan_joint", kTuckedShoulderPan * s);
    set(side + "_elbow_flex_joint", kTuckedElbowFlex);
  }
  // Torso down, unless the interior's centre is above the camera: then it rises by the difference (as far as its
  // range allows), so the robot looks into high shelves level rather than from below.
  set("torso_lift_joint", 0.0);
  // The head starts where the solve below starts, so the camera position the torso and stand-off are worked out
  // from, and so the pose, depend on c alone, not on where the last look left the head.
  set("head_pan_joint", kHeadStart[0]);
  set("head_tilt_joint", kHeadStart[1]);
  const int torso = mj_name2id(model, mjOBJ_JOINT, "torso_lift_joint");
  const auto camera = [&] {
    mj_kinematics(model, data);
    mj_camlight(model, data);
    return CameraPosition(data, camera_);
  };
  if (torso >= 0) {
    const double rise = target.z() - camera().z();
    set("torso_lift_joint", std::clamp(rise, model->jnt_range[2 * torso], model->jnt_range[2 * torso + 1]));
  }
  // Looking down into a shelf, the board above the opening hides the back of the floor unless the camera stands
  // far enough back: the line from the camera over the opening's top edge must reach the back wall at floor level,
  // i.e. a distance of at least depth * (camera height above the floor) / (opening height) - depth from the opening.
  const Eigen::Vector3d eye = frame.ToLocal(camera());
  if (eye.z() > in[2]) {
    const double needed = in[1] * eye.z() / in[2] - in[1] + kViewMargin;
    stand(std::clamp(needed - (-eye.y()), 0.0, kMaxStandOff - stand_off_));
  }
  // Head: Gauss-Newton on (pan, tilt) so that the target lies on the optical axis (zero x, y in camera frame).
  double angles[2] = {kHeadStart[0], kHeadStart[1]};
  const char* names[2] = {"head_pan_joint", "head_tilt_joint"};
  auto error = [&](const double* a, double* e) {
    set(names[0], a[0]);
    set(names[1], a[1]);
    mj_kinematics(model, data);
    mj_camlight(model, data);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(data->cam_xmat + 9 * camera_);
    const Eigen::Vector3d d = (r.transpose() * (target - CameraPosition(data, camera_))).normalized();
    e[0] = d.x();
    e[1] = d.y();
  };
  for (int iteration = 0; iteration < 10; ++iteration) {
    double e[2], j[2][2];
    error(angles, e);
    for (int k = 0; k < 2; ++k) {
      double shifted[2] = {angles[0], angles[1]}, ek[2];
      shifted[k] += 1e-5;
      error(shifted, ek);
      j[0][k] = (ek[0] - e[0]) / 1e-5;
      j[1][k] = (ek[1] - e[1]) / 1e-5;
    }
    const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if (std::abs(det) < 1e-12) break;
    angles[0] -= (j[1][1] * e[0] - j[0][1] * e[1]) / det;
    angles[1] -= (-j[1][0] * e[0] + j[0][0] * e[1]) / det;
    for (int k = 0; k < 2; ++k) {
      const int joint = mj_name2id(model, mjOBJ_JOINT, names[k]);
      angles[k] = std::clamp(angles[k], model->jnt_range[2 * joint], model->jnt_range[2 * joint + 1]);
    }
  }
  set(names[0], angles[0]);
  set(names[1], angles[1]);
  physics_.UpdateDerived();
  return camera_;
}

RobotPlacement RobotRig::PlacementNow() const {
  const mjModel* m = physics_.model();
  const mjData* d = physics_.data();
  return {JointValue(m, d, "base_x"),           JointValue(m, d, "base_y"),
          JointValue(m, d, "base_yaw"),         JointValue(m, d, "torso_lift_joint"),
          JointValue(m, d, "head_pan_joint"), JointValue(m, d, "head_tilt_joint")};
}

double RobotTravel::Seconds(const RobotPlacement& from, const RobotPlacement& to) const {
  // The base turns the short way round (its yaw joint has no limits).
  const double turn = std::abs(std::remainder(to.yaw - from.yaw, 2.0 * M_PI));
  return std::hypot(to.x - from.x, to.y - from.y) / kBaseSpeed + turn / kBaseTurnSpeed +
         std::abs(to.torso - from.torso) / torso_speed_ +
         std::max(std::abs(to.head_pan - from.head_pan) / head_pan_speed_,
                  std::abs(to.head_tilt - from.head_tilt) / head_tilt_speed_);
}

}  // namespace rummage
