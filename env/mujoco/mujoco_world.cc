#include "env/mujoco/mujoco_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/manipulation/arm_model.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/physics_health.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage {

MujocoWorld::MujocoWorld(const Domain& domain, const Catalog& catalog, const ObjectLibrary& objects,
                         const MujocoWorldOptions& options, Use use)
    : DomainWorld(domain),
      options_(options),
      use_(use),
      layout_(LayoutScene(domain, options.Layout())),
      num_types_(static_cast<int>(catalog.size())),
      rng_(0) {
  if (const std::optional<OptionProblem> problem = options_.Problem()) {
    throw InputError("mujoco world options", problem->key, problem->message);
  }
  InstallMujocoHandlers();
  const std::string robot = options_.robot_urdf.empty()    ? std::string()
                            : !options_.robot_mjcf.empty() ? options_.robot_mjcf
                                                           : UrdfToMjcf(options_.robot_urdf, options_.robot_extras);
  if (objects.size() != catalog.size()) {
    throw InputError("mujoco world", "objects", "the object library does not match the catalog");
  }
  // Impossible geometry (overlaps, objects outside their cupboard or of the wrong size) would start the physics
  // in interpenetration: refuse it here too, not only when a domain is read from a file.
  domain.Validate(catalog, "mujoco world domain");
  SceneOptions scene{options_.width, options_.height, robot, options_.Layout(), options_.max_contacts, {}};
  // Compiled with small physics memory (the compiler makes and clears an mjData of the <size> it reads); this
  // world's own mjData then gets what its physics needs. The sizes change nothing else in the model
  // (tests/env/mujoco/mujoco_world_test.cc).
  scene.sizes = CompileSizes(domain, scene);
  model_ = LoadMjcfString(DomainToMjcf(domain, objects, scene), "domain scene");
  if (use_ == Use::kSimulate) {
    const SceneSizes physics = PhysicsSizes(domain, scene);
    model_->njmax = static_cast<int>(physics.njmax);
    model_->nconmax = static_cast<int>(physics.nconmax);
    model_->nstack = static_cast<int>(physics.nstack);
  }
  if (!robot.empty()) {
    robot_camera_ = mj_name2id(model_.get(), mjOBJ_CAMERA, options_.robot_camera.c_str());
    if (robot_camera_ < 0) {
      throw InputError(options_.robot_extras, "camera.name", "no camera '" + options_.robot_camera + "' on the robot");
    }
  }
  data_.reset(mj_makeData(model_.get()));
  renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), options_.width, options_.height,
                                                  OffscreenRenderer::Buffers::kPerception);
  object_of_geom_.assign(static_cast<size_t>(model_->ngeom), -1);
  std::vector<int> object_of_body(static_cast<size_t>(model_->nbody), -1);
  for (size_t i = 0; i < domain_.objects.size(); ++i) {
    const int body = mj_name2id(model_.get(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
    object_of_body[static_cast<size_t>(body)] = static_cast<int>(i);
    qpos_of_object_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
    dof_of_object_.push_back(model_->jnt_dofadr[model_->body_jntadr[body]]);
  }
  for (int g = 0; g < model_->ngeom; ++g) {
    object_of_geom_[static_cast<size_t>(g)] = object_of_body[static_cast<size_t>(model_->geom_bodyid[g])];
  }
  // The robot's geoms collide from here on. A view-only world only renders: it needs none of it.
  if (options_.removal == RemovalStrategy::kPr2Arm && use_ == Use::kSimulate) SetUpArm();
  geom_contype_.assign(model_->geom_contype, model_->geom_contype + model_->ngeom);
  geom_conaffinity_.assign(model_->geom_conaffinity, model_->geom_conaffinity + model_->ngeom);
  Reset(0);
}

void MujocoWorld::UpdateDerived() {
  if (use_ == Use::kSimulate) {
    mj_forward(model_.get(), data_.get());
  } else {
    mj_kinematics(model_.get(), data_.get());  // poses of bodies, geoms, cameras and lights: all a render reads
    mj_camlight(model_.get(), data_.get());
  }
}

void MujocoWorld::Reset(uint64_t seed) {
  mj_resetData(model_.get(), data_.get());
  UpdateDerived();
  ForgetSeenAndRemoved();
  reported_type_.assign(domain_.objects.size(), -1);
  removed_count_ = 0;
  rng_.Seed(seed);
  seed_ = seed;
  plans_.clear();
  arm_planning_pending_ = 0.0;
  robot_at_ = PlacementNow();
}

void MujocoWorld::StepPhysics() {
  if (driving_) DriveRobot();
  mj_step(model_.get(), data_.get());
  for (const Held& h : held_) {  // gravity moved them by g dt^2 at most: back to where they rest
    const int q = qpos_of_object_[static_cast<size_t>(h.object)], v = dof_of_object_[static_cast<size_t>(h.object)];
    std::copy(h.qpos.begin(), h.qpos.end(), data_->qpos + q);
    std::fill(data_->qvel + v, data_->qvel + v + 6, 0.0);
  }
  if (listener_ != nullptr) listener_->OnPhysicsFrame(PhysicsFrame{data_->time});
}

void MujocoWorld::Simulate(int steps) {
  for (int i = 0; i < steps; ++i) StepPhysics();
}

double MujocoWorld::ActionCost(const Action& action) const {
  const bool arm = !arms_.empty();
  if (action.kind == Action::Kind::kLook) {
    if (!arm || action.container < 0 || action.container >= num_containers()) return 0.0;
    return TravelSeconds(robot_at_, look_placements_[static_cast<size_t>(action.container)]);
  }
  if (action.object < 0 || action.object >= static_cast<int>(domain_.objects.size())) return 0.0;
  if (!arm) return RemovalCost(options_.cost_model, domain_.objects[static_cast<size_t>(action.object)].box);
  if (removed_[static_cast<size_t>(action.object)]) return 0.0;
  const CachedPlan& cached = CachedPlanFor(action.object);
  return cached.plan.ok() && cached.executed == Refusal::kNone ? ArmRemovalSeconds(action.object, cached.plan)
                                                               : std::numeric_limits<double>::infinity();
}

Box3 MujocoWorld::CurrentBox(int o) const {
  const int q = qpos_of_object_[static_cast<size_t>(o)];
  const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
  const Eigen::Vector3d moved = container_frame(object.container).DirectionToLocal(
      Eigen::Vector3d(data_->qpos + q) - Eigen::Vector3d(model_->qpos0 + q));
  Box3 box = object.box;
  for (int a = 0; a < 3; ++a) {
    box.min[a] += moved[a];
    box.max[a] += moved[a];
  }
  return box;
}

void MujocoWorld::SetJoint(const char* name, double value) {
  const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name);
  if (joint < 0) return;
  data_->qpos[model_->jnt_qposadr[joint]] = value;
  const int actuator = mj_name2id(model_.get(), mjOBJ_ACTUATOR, name);
  if (actuator >= 0) data_->ctrl[actuator] = value;  // the position servo holds it there
}

// Looking into a low shelf: how much farther back than strictly needed the robot stands, and how far it may go.
constexpr double kViewMargin = 0.05, kMaxStandOff = 3.0;
constexpr double kHeadStart[2] = {0.0, 0.5};  // pan, tilt (radians) where the head solve starts

int MujocoWorld::PoseRobotToLookAt(int c) {
  if (robot_camera_ < 0) return c;
  const auto& in = domain_.containers[static_cast<size_t>(c)].interior;
  const ContainerFrame& frame = container_frame(c);
  const Eigen::Vector3d target = frame.ToWorld(Eigen::Vector3d(in[0] / 2, in[1] / 2, in[2] / 2));
  // Base in front of the opening, facing it (the PR2's forward is +x: it turns to the frame's +y). Arms tucked.
  const auto stand = [&](double back) {
    const Eigen::Vector3d base = frame.ToWorld(Eigen::Vector3d(in[0] / 2, -options_.stand_off - back, 0.0));
    SetJoint("base_x", base.x());
    SetJoint("base_y", base.y());
  };
  stand(0.0);
  SetJoint("base_yaw", frame.InwardHeading());
  for (const char* side : {"l", "r"}) {
    const double s = side[0] == 'l' ? 1.0 : -1.0;
    SetJoint((std::string(side) + "_shoulder_pan_joint").c_str(), kTuckedShoulderPan * s);
    SetJoint((std::string(side) + "_elbow_flex_joint").c_str(), kTuckedElbowFlex);
  }
  // Torso down, unless the interior's centre is above the camera: then it rises by the difference (as far as its
  // range allows), so the robot looks into high shelves level rather than from below.
  SetJoint("torso_lift_joint", 0.0);
  // The head starts where the solve below starts, so the camera position the torso and stand-off are worked out
  // from, and so the pose, depend on c alone, not on where the last look left the head.
  SetJoint("head_pan_joint", kHeadStart[0]);
  SetJoint("head_tilt_joint", kHeadStart[1]);
  const int torso = mj_name2id(model_.get(), mjOBJ_JOINT, "torso_lift_joint");
  const auto camera = [&] {
    mj_kinematics(model_.get(), data_.get());
    mj_camlight(model_.get(), data_.get());
    return CameraPosition(data_.get(), robot_camera_);
  };
  if (torso >= 0) {
    const double rise = target.z() - camera().z();
    SetJoint("torso_lift_joint", std::clamp(rise, model_->jnt_range[2 * torso], model_->jnt_range[2 * torso + 1]));
  }
  // Looking down into a shelf, the board above the opening hides the back of the floor unless the camera stands
  // far enough back: the line from the camera over the opening's top edge must reach the back wall at floor level,
  // i.e. a distance of at least depth * (camera height above the floor) / (opening height) - depth from the opening.
  const Eigen::Vector3d eye = frame.ToLocal(camera());
  if (eye.z() > in[2]) {
    const double needed = in[1] * eye.z() / in[2] - in[1] + kViewMargin;
    stand(std::clamp(needed - (-eye.y()), 0.0, kMaxStandOff - options_.stand_off));
  }
  // Head: Gauss-Newton on (pan, tilt) so that the target lies on the optical axis (zero x, y in camera frame).
  double angles[2] = {kHeadStart[0], kHeadStart[1]};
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
  UpdateDerived();
  return robot_camera_;
}

int MujocoWorld::ReportedType(int object) {
  int& reported = reported_type_[static_cast<size_t>(object)];
  if (reported < 0) {
    reported = domain_.objects[static_cast<size_t>(object)].type;
    if (num_types_ > 1 && options_.confusion_rate > 0.0 && rng_.Uniform() < options_.confusion_rate) {
      const int other = static_cast<int>(rng_.Below(static_cast<uint64_t>(num_types_ - 1)));
      reported = other < reported ? other : other + 1;
    }
  }
  return reported;
}

bool MujocoWorld::InsideOwnContainer(int o) const {
  const Box3 box = CurrentBox(o);
  const auto& in = domain_.containers[static_cast<size_t>(domain_.objects[static_cast<size_t>(o)].container)].interior;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (box.min[a] + box.max[a]);
    if (!(centre >= 0.0 && centre <= in[a])) return false;
  }
  return true;
}

bool MujocoWorld::ApartFrom(int o, int c) const {
  return removed_[static_cast<size_t>(o)] ||
         (domain_.objects[static_cast<size_t>(o)].container != c && InsideOwnContainer(o));
}

std::vector<uint8_t> MujocoWorld::GeomsHiddenFromLook(int c) const {
  std::vector<uint8_t> away(domain_.objects.size(), 0);  // by object
  for (size_t o = 0; o < domain_.objects.size(); ++o) away[o] = ApartFrom(static_cast<int>(o), c);
  std::vector<uint8_t> hidden(object_of_geom_.size(), 0);
  for (size_t g = 0; g < object_of_geom_.size(); ++g) {
    const int object = object_of_geom_[g];
    hidden[g] = object >= 0 && away[static_cast<size_t>(object)];
  }
  return hidden;
}

Frame MujocoWorld::RenderPicture() {
  if (!picture_renderer_) {
    picture_renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), options_.width, options_.height);
  }
  Frame picture;
  picture_renderer_->Render(data_.get(), camera_ >= 0 ? camera_ : ViewCamera(0), &picture);
  return picture;
}

std::vector<int> MujocoWorld::ObjectsInView(int c) {
  camera_ = PoseRobotToLookAt(c);
  const std::vector<uint8_t> hidden = GeomsHiddenFromLook(c);
  renderer_->RenderPerception(data_.get(), camera_, &frame_, &hidden);
  std::vector<int> pixels(domain_.objects.size(), 0);  // over all of an object's geoms
  for (const GeomDetection& d : DetectGeoms(frame_, 1)) {
    const int object = object_of_geom_[static_cast<size_t>(d.geom)];
    if (object >= 0) pixels[static_cast<size_t>(object)] += d.pixels;
  }
  std::vector<int> visible;
  for (size_t object = 0; object < pixels.size(); ++object) {
    // Seen through the opening of its own cupboard only.
    if (pixels[object] >= options_.min_pixels && domain_.objects[object].container == c && !removed_[object]) {
      visible.push_back(static_cast<int>(object));
    }
  }
  return visible;
}

Observation MujocoWorld::Look(int c, StepInfo* info) {
  const std::vector<int> visible = ObjectsInView(c);
  const int camera = camera_;
  Observation observation;
  observation.posed_boxes = true;
  int missed = 0;
  for (int object : visible) {  // in id order, so the detector's draws are deterministic
    if (seen_[static_cast<size_t>(object)]) continue;
    if (options_.miss_rate > 0.0 && rng_.Uniform() < options_.miss_rate) {
      ++missed;
      continue;
    }
    seen_[static_cast<size_t>(object)] = true;
    observation.objects.push_back({object, ReportedType(object), c, CurrentBox(object)});
  }
  info->visible_objects = static_cast<int>(visible.size());
  info->missed_detections = missed;
  PointCloudSighting cloud;
  cloud.container = c;
  const ContainerFrame& frame = container_frame(c);
  cloud.points = DepthToWorldPoints(frame_, model_.get(), data_.get(), camera, options_.cloud_stride);
  for (Eigen::Vector3d& p : cloud.points) p = frame.ToLocal(p);
  cloud.origin = frame.ToLocal(CameraPosition(data_.get(), camera));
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

std::array<Eigen::Vector3d, 3> ScriptedRemovalPath(const Eigen::Vector3d& p0, double headroom, double depth,
                                                   const ContainerFrame& frame) {
  const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(0, 0, std::clamp(headroom - 0.002, 0.0, 0.01));
  // Out along the world axis the frame's y lies on (s: which way is in), to the opening's plane and past it.
  const Eigen::Vector3d inward = frame.DirectionToWorld(Eigen::Vector3d::UnitY());
  const int axis = frame.quarter_turns % 2 == 0 ? 1 : 0;
  const double s = inward[axis];
  Eigen::Vector3d p2 = p1;
  p2[axis] = frame.origin[axis] - s * 0.03 - s * 0.5 * depth;
  return {p0, p1, p2};
}

void MujocoWorld::HoldStillAllBut(int c, int o) {
  ReleaseHeld();
  std::vector<bool> held(domain_.objects.size(), false);
  for (size_t i = 0; i < domain_.objects.size(); ++i) {
    held[i] = static_cast<int>(i) != o && ApartFrom(static_cast<int>(i), c);
    if (!held[i]) continue;
    Held h{static_cast<int>(i), {}, {}, {}};
    const int q = qpos_of_object_[i], v = dof_of_object_[i];
    std::copy(data_->qpos + q, data_->qpos + q + 7, h.qpos.begin());
    std::copy(data_->qvel + v, data_->qvel + v + 6, h.qvel.begin());
    std::copy(data_->qacc_warmstart + v, data_->qacc_warmstart + v + 6, h.qacc_warmstart.begin());
    held_.push_back(h);
  }
  for (int g = 0; g < model_->ngeom; ++g) {
    const int object = object_of_geom_[static_cast<size_t>(g)];
    if (object >= 0 && held[static_cast<size_t>(object)]) model_->geom_contype[g] = model_->geom_conaffinity[g] = 0;
  }
}

void MujocoWorld::ReleaseHeld() {
  for (const Held& h : held_) {
    const int q = qpos_of_object_[static_cast<size_t>(h.object)], v = dof_of_object_[static_cast<size_t>(h.object)];
    std::copy(h.qpos.begin(), h.qpos.end(), data_->qpos + q);
    std::copy(h.qvel.begin(), h.qvel.end(), data_->qvel + v);
    std::copy(h.qacc_warmstart.begin(), h.qacc_warmstart.end(), data_->qacc_warmstart + v);
  }
  held_.clear();
  std::copy(geom_contype_.begin(), geom_contype_.end(), model_->geom_contype);
  std::copy(geom_conaffinity_.begin(), geom_conaffinity_.end(), model_->geom_conaffinity);
}

double MujocoWorld::CarryOut(int o) {
  const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
  HoldStillAllBut(object.container, o);
  struct Release {
    MujocoWorld& world;
    ~Release() { world.ReleaseHeld(); }  // also when the physics fails mid-removal
  } release{*this};
  const int q = qpos_of_object_[static_cast<size_t>(o)], dof = dof_of_object_[static_cast<size_t>(o)];
  const std::vector<Eigen::Vector3d> start = ObjectPositions();
  // Waypoints of the object's centre: up by at most 1 cm (less if the top board is nearer), then straight out of
  // the opening until its back face is 3 cm in front of it. Joint velocities follow the path, so contacts see a
  // moving body; the orientation is held as it stood.
  const ContainerFrame& frame = container_frame(object.container);
  const Eigen::Vector3d origin = frame.origin;
  const Eigen::Vector3d p0(data_->qpos + q);
  const Eigen::Vector4d quat(data_->qpos + q + 3);
  const double top = p0.z() + 0.5 * (object.box.max[2] - object.box.min[2]);  // at most the scaled body's top
  const double headroom = origin.z() + domain_.containers[static_cast<size_t>(object.container)].interior[2] - top;
  const auto [start_point, p1, p2] = ScriptedRemovalPath(p0, headroom, object.box.max[1] - object.box.min[1], frame);
  const double dt = model_->opt.timestep;
  const auto hold = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& velocity) {
    for (int a = 0; a < 3; ++a) {
      data_->qpos[q + a] = p[a];
      data_->qpos[q + 3 + a] = quat[a];
      data_->qvel[dof + a] = velocity[a];
      data_->qvel[dof + 3 + a] = 0.0;
    }
    data_->qpos[q + 6] = quat[3];
  };
  for (const auto& [from, to, speed] : {std::tuple{p0, p1, kScriptedLiftSpeed}, std::tuple{p1, p2, kScriptedSlideSpeed}}) {
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / speed / dt)));
    const Eigen::Vector3d velocity = (to - from) / (steps * dt);
    for (int k = 1; k <= steps; ++k) {
      hold(from + (to - from) * (static_cast<double>(k) / steps), velocity);
      StepPhysics();
    }
  }
  PutOnSideTable(o, p0.z() - origin.z(), quat);
  Simulate(static_cast<int>(options_.settle_seconds / dt));
  return LargestDisplacement(start, o);
}

std::vector<Eigen::Vector3d> MujocoWorld::ObjectPositions() const {
  std::vector<Eigen::Vector3d> positions;
  for (size_t i = 0; i < domain_.objects.size(); ++i) positions.emplace_back(data_->qpos + qpos_of_object_[i]);
  return positions;
}

double MujocoWorld::LargestDisplacement(const std::vector<Eigen::Vector3d>& start, int moved) const {
  double largest = 0.0;
  for (size_t i = 0; i < domain_.objects.size(); ++i) {
    if (removed_[i] || static_cast<int>(i) == moved) continue;
    largest = std::max(largest, (Eigen::Vector3d(data_->qpos + qpos_of_object_[i]) - start[i]).norm());
  }
  return largest;
}

void MujocoWorld::PutOnSideTable(int o, double above_floor, const Eigen::Vector4d& quat) {
  const int q = qpos_of_object_[static_cast<size_t>(o)], dof = dof_of_object_[static_cast<size_t>(o)];
  const Eigen::Vector3d slot = SideTableSlot(removed_count_);
  Eigen::Map<Eigen::Vector3d>(data_->qpos + q) = Eigen::Vector3d(slot.x(), slot.y(), slot.z() + above_floor + 1e-4);
  Eigen::Map<Eigen::Vector4d>(data_->qpos + q + 3) = quat;
  std::fill(data_->qvel + dof, data_->qvel + dof + 6, 0.0);
  mj_forward(model_.get(), data_.get());
}

StepResult MujocoWorld::Step(const Action& action) {
  if (use_ == Use::kViewOnly) throw std::logic_error("a view-only MujocoWorld cannot step");
  WarningCounter warnings(data_.get());
  try {
    return StepUnguarded(action, warnings);
  } catch (const PhysicsError& e) {
    // MuJoCo gave up on this state (mju_error): the step's physics are void, which ends the episode as unstable.
    StepResult result;
    result.info.physics_unstable = true;
    result.info.physics_warnings = warnings.Take();
    ++result.info.physics_warnings["error"];
    result.info.sim_time = data_->time;
    return result;
  }
}

StepResult MujocoWorld::StepUnguarded(const Action& action, WarningCounter& warnings) {
  StepResult result;
  const bool arm = !arms_.empty();
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) {
      return StepResult::Refused(Refusal::kNoSuchContainer, "look: no such container");
    }
    result.cost = ActionCost(action);
    result.observation = Look(action.container, &result.info);
    if (arm) {
      result.info.motion_s = result.cost;
      robot_at_ = look_placements_[static_cast<size_t>(action.container)];
    }
  } else {
    const int o = action.object;
    std::string why;
    const Refusal refusal = domain_.RemovalRefusal(o, seen_, removed_, &why);
    if (refusal != Refusal::kNone) return StepResult::Refused(refusal, "remove: " + why);
    const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
    const Box3 was = CurrentBox(o);
    if (arm) {
      if (!ArmRemovalStep(o, &result)) return result;  // refused, the world as it was
    } else {
      // The robot stands at the cupboard it takes from (it may have looked elsewhere last), so its head camera
      // watches the removal.
      camera_ = PoseRobotToLookAt(object.container);
      result.info.disturbance_m = CarryOut(o);
      result.cost = ActionCost(action);
    }
    removed_[static_cast<size_t>(o)] = true;
    ++removed_count_;
    result.observation = Look(object.container, &result.info);
    result.observation.free_space.push_back({object.container, was});
    if (arm) robot_at_ = look_placements_[static_cast<size_t>(object.container)];
  }
  result.info.sim_time = data_->time;
  result.info.physics_unstable = warnings.Unstable();
  result.info.physics_warnings = warnings.Take();
  return result;
}

}  // namespace rummage
