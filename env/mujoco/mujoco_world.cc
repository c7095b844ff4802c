#include "env/mujoco/mujoco_world.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage {

bool MujocoWorldOptions::IsValid(std::string* error) const {
  if (width < 16 || height < 16 || width > 1920 || height > 1440) {
    *error = "camera resolution must be between 16x16 and 1920x1440";
  } else if (min_pixels < 1) {
    *error = "min_pixels must be at least 1";
  } else if (cloud_stride < 1) {
    *error = "cloud_stride must be at least 1";
  } else if (!(max_range > 0.0)) {
    *error = "max_range must be positive";
  } else if (!(settle_seconds >= 0.0 && settle_seconds <= 10.0)) {
    *error = "settle_seconds must be in [0, 10]";
  } else {
    return true;
  }
  return false;
}

MujocoWorld::MujocoWorld(const Domain& domain, const Catalog& catalog, const MujocoWorldOptions& options)
    : domain_(domain), options_(options), layout_(LayoutScene(domain)) {
  std::string error;
  if (!options_.IsValid(&error)) throw InputError("mujoco world", "options", error);
  const std::string robot =
      options_.robot_urdf.empty() ? std::string() : UrdfToMjcf(options_.robot_urdf, options_.robot_extras);
  model_ = LoadMjcfString(DomainToMjcf(domain, catalog, options_.width, options_.height, 400.0, robot), "domain scene");
  if (!robot.empty()) {
    robot_camera_ = mj_name2id(model_.get(), mjOBJ_CAMERA, options_.robot_camera.c_str());
    if (robot_camera_ < 0) throw InputError(options_.robot_extras, "camera.name", "no camera '" + options_.robot_camera + "' on the robot");
  }
  data_.reset(mj_makeData(model_.get()));
  renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), options_.width, options_.height);
  object_of_geom_.assign(static_cast<size_t>(model_->ngeom), -1);
  for (size_t i = 0; i < domain_.objects.size(); ++i) {
    const std::string name = "object_" + std::to_string(i);
    const int geom = mj_name2id(model_.get(), mjOBJ_GEOM, name.c_str());
    const int body = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
    object_of_geom_[static_cast<size_t>(geom)] = static_cast<int>(i);
    qpos_of_object_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
  }
  Reset(0);
}

void MujocoWorld::Reset(uint64_t /*seed*/) {
  // Perception is noise-free, so the seed changes nothing yet; it is taken for the noisy detector to come.
  mj_resetData(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
  seen_.assign(domain_.objects.size(), false);
  removed_.assign(domain_.objects.size(), false);
  removed_count_ = 0;
}

void MujocoWorld::Simulate(int steps) {
  for (int i = 0; i < steps; ++i) mj_step(model_.get(), data_.get());
}

double MujocoWorld::ActionCost(const Action& action) const { return action.kind == Action::Kind::kLook ? 0.0 : 1.0; }

bool MujocoWorld::Blocked(int object) const { return domain_.RemovalBlocked(object, removed_); }

std::vector<int> MujocoWorld::RemovableObjects(int container) const {
  std::vector<int> ids;
  for (int id : domain_.ObjectsIn(container)) {
    if (seen_[static_cast<size_t>(id)] && !removed_[static_cast<size_t>(id)] && !Blocked(id)) ids.push_back(id);
  }
  return ids;
}

void MujocoWorld::SetJoint(const char* name, double value) {
  const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name);
  if (joint < 0) return;
  data_->qpos[model_->jnt_qposadr[joint]] = value;
  const int actuator = mj_name2id(model_.get(), mjOBJ_ACTUATOR, name);
  if (actuator >= 0) data_->ctrl[actuator] = value;  // the position servo holds it there
}

int MujocoWorld::PoseRobotToLookAt(int c) {
  if (robot_camera_ < 0) return c;
  const auto& in = domain_.containers[static_cast<size_t>(c)].interior;
  const Eigen::Vector3d target =
      layout_.container_origins[static_cast<size_t>(c)] + Eigen::Vector3d(in[0] / 2, in[1] / 2, in[2] / 2);
  // Base in front of the opening, facing it (the PR2's forward is +x; yaw pi/2 turns it to +y). Arms tucked.
  SetJoint("base_x", target.x());
  SetJoint("base_y", -options_.stand_off);
  SetJoint("base_yaw", M_PI / 2);
  SetJoint("torso_lift_joint", 0.0);
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? 1.0 : -1.0;
    SetJoint((std::string(side) + "_shoulder_pan_joint").c_str(), 1.8 * s);
    SetJoint((std::string(side) + "_elbow_flex_joint").c_str(), -2.0);
  }
  // Head: Gauss-Newton on (pan, tilt) so that the target lies on the optical axis (zero x, y in camera frame).
  double angles[2] = {0.0, 0.5};
  const char* names[2] = {"head_pan_joint", "head_tilt_joint"};
  auto error = [&](const double* a, double* e) {
    SetJoint(names[0], a[0]);
    SetJoint(names[1], a[1]);
    mj_kinematics(model_.get(), data_.get());
    mj_camlight(model_.get(), data_.get());
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(data_->cam_xmat + 9 * robot_camera_);
    const Eigen::Vector3d d = (r.transpose() * (target - CameraPosition(data_.get(), robot_camera_))).normalized();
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
      const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, names[k]);
      angles[k] = std::clamp(angles[k], model_->jnt_range[2 * joint], model_->jnt_range[2 * joint + 1]);
    }
  }
  SetJoint(names[0], angles[0]);
  SetJoint(names[1], angles[1]);
  mj_forward(model_.get(), data_.get());
  return robot_camera_;
}

Observation MujocoWorld::Look(int c) {
  const int camera = PoseRobotToLookAt(c);
  renderer_->Render(data_.get(), camera, &frame_);
  Observation observation;
  for (const GeomDetection& d : DetectGeoms(frame_, options_.min_pixels)) {
    const int object = object_of_geom_[static_cast<size_t>(d.geom)];
    if (object < 0 || seen_[static_cast<size_t>(object)] || removed_[static_cast<size_t>(object)]) continue;
    const DomainObject& o = domain_.objects[static_cast<size_t>(object)];
    if (o.container != c) continue;  // seen through the opening of its own cupboard only
    seen_[static_cast<size_t>(object)] = true;
    observation.objects.push_back({object, o.type, o.container, o.box});
  }
  PointCloudSighting cloud;
  cloud.container = c;
  const Eigen::Vector3d& origin = layout_.container_origins[static_cast<size_t>(c)];
  cloud.points = DepthToWorldPoints(frame_, model_.get(), data_.get(), camera, options_.cloud_stride);
  for (Eigen::Vector3d& p : cloud.points) p -= origin;
  cloud.origin = CameraPosition(data_.get(), camera) - origin;
  // Rays need to reach only the back of this cupboard: beyond it they would cost octree updates for nothing.
  const auto& in = domain_.containers[static_cast<size_t>(c)].interior;
  double reach = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) * in[0], ((corner >> 1) & 1) * in[1], ((corner >> 2) & 1) * in[2]);
    reach = std::max(reach, (p - cloud.origin).norm());
  }
  cloud.max_range = std::min(options_.max_range, reach + 0.05);
  observation.clouds.push_back(std::move(cloud));
  return observation;
}

StepResult MujocoWorld::Step(const Action& action) {
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) {
      return StepResult{false, "look: no such container", {}, 0.0};
    }
    return StepResult{true, "", Look(action.container), ActionCost(action)};
  }
  const int o = action.object;
  if (o < 0 || o >= static_cast<int>(domain_.objects.size())) return StepResult{false, "remove: no such object", {}, 0.0};
  if (removed_[static_cast<size_t>(o)]) return StepResult{false, "remove: object was already removed", {}, 0.0};
  if (!seen_[static_cast<size_t>(o)]) return StepResult{false, "remove: object has not been seen", {}, 0.0};
  if (Blocked(o)) return StepResult{false, "remove: another object is in front of it", {}, 0.0};
  // Scripted removal: out of the opening onto the side table (a row of slots in front of the cupboards, on the
  // floor), velocities zeroed, then a short settle.
  const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
  const int q = qpos_of_object_[static_cast<size_t>(o)];
  data_->qpos[q + 0] = -1.0 - 0.35 * (removed_count_ % 10);
  data_->qpos[q + 1] = -1.5 - 0.35 * (removed_count_ / 10);
  data_->qpos[q + 2] = 0.5 * (object.box.max[2] - object.box.min[2]) + 1e-4;
  data_->qpos[q + 3] = 1.0;
  data_->qpos[q + 4] = data_->qpos[q + 5] = data_->qpos[q + 6] = 0.0;
  const int dof = model_->jnt_dofadr[model_->body_jntadr[model_->geom_bodyid[mj_name2id(
      model_.get(), mjOBJ_GEOM, ("object_" + std::to_string(o)).c_str())]]];
  for (int k = 0; k < 6; ++k) data_->qvel[dof + k] = 0.0;
  removed_[static_cast<size_t>(o)] = true;
  ++removed_count_;
  mj_forward(model_.get(), data_.get());
  Simulate(static_cast<int>(options_.settle_seconds / model_->opt.timestep));
  StepResult result{true, "", Look(object.container), ActionCost(action)};
  result.observation.free_space.push_back({object.container, object.box});
  return result;
}

}  // namespace rummage
