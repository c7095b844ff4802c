// The MuJoCo world's pr2-arm removals (MujocoWorld, removal "pr2-arm"): the plan is ArmManipulator's; this file
// carries it out with the physics running.
//
// How the robot moves: its joints follow the planned, time-parameterised motion exactly (every physics step starts
// with the robot's qpos and qvel where the motion has them), as an ideally position-controlled robot would. The
// objects are dynamic: whatever the arm, the hand or the held object touches reacts, and the disturbance is measured
// as for scripted removals. (A servo-tracked arm was tried first: under its own weight the PR2's torso servo sagged
// by 0.6 m, and its tracking error would leave the checked path; session 7's note.)
//
// How the object is held: a rigid hold switched on when the gripper reaches its grasp pose. From then on the object's
// free joint follows the tool frame at the pose it had relative to it at contact, with the matching velocities, and
// its contacts with the robot are off (the fingers rest on it), while it still collides with everything else. Face
// grasps (objects standing 1 mm from their neighbours cannot be reached round) give friction nothing to hold, so a
// hold that does not rely on friction is the only one that carries them.
//
// Failures are refusals and the world is put back as it was: the object was pushed more than kGraspSlip away while
// the gripper approached (kDropped: the hold would close on nothing), or the arm, the hand or the held object went
// more than kFixedPenetration into a cupboard or the side table (kArmCollision). No IK and no path are the plan's
// refusals (kNoIk, kNoPath), found before anything moves.
//
// What is not simulated, and charged as time: the base's drives (to where it stands, from the cupboard to the side
// table and back, to where it looks), at kBaseSpeed; the torso and the head at their URDF velocity limits. Putting
// the object down on the side table is as for scripted removals.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/motion/urdf_model.h"

namespace rummage {
namespace {

constexpr double kGraspSlip = 0.01;          // metres
constexpr double kFixedPenetration = 0.01;   // metres
constexpr double kCloseSeconds = 0.3;        // the gripper closing on a straddled object
constexpr double kFingerHalfWidth = 0.005;   // the PR2's fingers are 1 cm thick
// Collision bits in pr2-arm worlds: the robot's geoms (contype kRobotBit, conaffinity 0) collide with every geom
// that has kRobotBit in its conaffinity: everything but the floor plane (on which the base is driven, not rolled)
// and the robot itself (the planner keeps the arm off the robot).
constexpr int kRobotBit = 2;

int JointId(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_JOINT, name); }

double JointValue(const mjModel* m, const mjData* d, const char* name) {
  const int j = JointId(m, name);
  return j < 0 ? 0.0 : d->qpos[m->jnt_qposadr[j]];
}

// How many physics steps a motion of `seconds` takes: executions and estimates count alike.
int StepsFor(double seconds, double dt) { return std::max(0, static_cast<int>(std::ceil(seconds / dt - 1e-9))); }

std::vector<Eigen::VectorXd> Joined(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  std::vector<Eigen::VectorXd> path = a;
  for (const Eigen::VectorXd& q : b) {
    if (path.empty() || (q - path.back()).norm() > 1e-12) path.push_back(q);
  }
  return path;
}

const char* BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name != nullptr ? name : "world";
}

}  // namespace

const char* RemovalStrategyName(RemovalStrategy strategy) { return NameIn(kRemovalStrategyNames, strategy); }

bool ParseRemovalStrategy(const std::string& name, RemovalStrategy* strategy) {
  return ParseIn(kRemovalStrategyNames, name, strategy);
}

void MujocoWorld::SetUpArm() {
  for (const std::string& side : options_.ArmSides()) {
    ArmOptions options = options_.arm;
    options.urdf = options_.robot_urdf;
    options.side = side;
    // Each arm's checker copies the model as it is now: the other arm is robot to it, tucked where the world has it.
    arms_.push_back({std::make_unique<ArmManipulator>(model_.get(), options), {}, {}});
  }
  mjModel* m = model_.get();
  robot_geom_.assign(static_cast<size_t>(m->ngeom), 0);
  std::vector<uint8_t> robot_body(static_cast<size_t>(m->nbody), 0);
  for (int b : arms_.front().arm->arm().robot_bodies) robot_body[static_cast<size_t>(b)] = 1;
  for (int g = 0; g < m->ngeom; ++g) {
    if (robot_body[static_cast<size_t>(m->geom_bodyid[g])]) {
      robot_geom_[static_cast<size_t>(g)] = 1;
      m->geom_contype[g] = kRobotBit;
      m->geom_conaffinity[g] = 0;
    } else if (m->geom_type[g] != mjGEOM_PLANE) {
      m->geom_conaffinity[g] |= kRobotBit;
    }
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) continue;
    robot_qpos_.push_back(m->jnt_qposadr[j]);
    robot_dof_.push_back(m->jnt_dofadr[j]);
    robot_actuator_.push_back(mj_name2id(m, mjOBJ_ACTUATOR, mj_id2name(m, mjOBJ_JOINT, j)));
  }
  const auto drive_index = [&](int qpos) {
    return static_cast<size_t>(std::find(robot_qpos_.begin(), robot_qpos_.end(), qpos) - robot_qpos_.begin());
  };
  for (ArmDrive& drive : arms_) {
    for (int qpos : drive.arm->arm().qpos) drive.joints.push_back(drive_index(qpos));
    for (int qpos : drive.arm->arm().finger_qpos) drive.fingers.push_back(drive_index(qpos));
  }
  base_x_drive_index_ = drive_index(m->jnt_qposadr[JointId(m, "base_x")]);
  base_y_drive_index_ = drive_index(m->jnt_qposadr[JointId(m, "base_y")]);
  // The torso's and the head's speeds, as the URDF states them.
  const auto urdf = LoadCheckedUrdf(options_.robot_urdf);
  const auto speed = [&](const char* name, double* value) {
    const auto joint = urdf->getJoint(name);
    if (joint && joint->limits && joint->limits->velocity > 0.0) *value = joint->limits->velocity;
  };
  speed("torso_lift_joint", &torso_speed_);
  speed("head_pan_joint", &head_pan_speed_);
  speed("head_tilt_joint", &head_tilt_speed_);
  // Where the robot stands and turns its head for each look: PoseRobotToLookAt depends on the container alone.
  for (int c = 0; c < num_containers(); ++c) {
    PoseRobotToLookAt(c);
    look_placements_.push_back(PlacementNow());
  }
  undo_.reset(mj_makeData(m));
}

MujocoWorld::RobotPlacement MujocoWorld::PlacementNow() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  return {JointValue(m, d, "base_x"),           JointValue(m, d, "base_y"),
          JointValue(m, d, "base_yaw"),         JointValue(m, d, "torso_lift_joint"),
          JointValue(m, d, "head_pan_joint"), JointValue(m, d, "head_tilt_joint")};
}

double MujocoWorld::TravelSeconds(const RobotPlacement& from, const RobotPlacement& to) const {
  // The base turns the short way round (its yaw joint has no limits).
  const double turn = std::abs(std::remainder(to.yaw - from.yaw, 2.0 * M_PI));
  return std::hypot(to.x - from.x, to.y - from.y) / kBaseSpeed + turn / kBaseTurnSpeed +
         std::abs(to.torso - from.torso) / torso_speed_ +
         std::max(std::abs(to.head_pan - from.head_pan) / head_pan_speed_,
                  std::abs(to.head_tilt - from.head_tilt) / head_tilt_speed_);
}

const RemovalPlan& MujocoWorld::PlanFor(int o) const { return CachedPlanFor(o).plan; }

const MujocoWorld::CachedPlan& MujocoWorld::CachedPlanFor(int o) const {
  CachedPlan& cached = plans_[o];
  if (cached.scene == removed_count_) return cached;
  const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
  const int object_body = mj_name2id(model_.get(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str());
  // Its own seed per object and scene, so a plan does not depend on which plans were asked for before.
  const uint64_t seed = seed_ * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(o) * 1315423911ULL +
                        static_cast<uint64_t>(removed_count_);
  std::vector<ArmManipulator*> arms;
  for (const ArmDrive& drive : arms_) arms.push_back(drive.arm.get());
  double planning = 0.0;
  cached.plan = PlanRemovalWithFirstArm(arms, data_.get(), object_body, CurrentBox(o), container_frame(object.container),
                                        domain_.containers[static_cast<size_t>(object.container)].interior, seed, &planning);
  arm_planning_pending_ += planning;
  cached.executed = Refusal::kNone;
  cached.executed_why.clear();
  cached.scene = removed_count_;
  cached.object_at = Eigen::Vector3d(data_->qpos + qpos_of_object_[static_cast<size_t>(o)]);
  return cached;
}

const MujocoWorld::ArmDrive& MujocoWorld::ArmFor(const RemovalPlan& plan) const {
  for (const ArmDrive& drive : arms_) {
    if (drive.arm->options().side == plan.side) return drive;
  }
  return arms_.front();  // a refused plan of no arm's: nothing runs
}

double MujocoWorld::ArmDrivingSeconds(int o, const RemovalPlan& plan) const {
  const StandPose& s = plan.stand;
  const StandPose b = plan.Behind(plan.base_retreat);
  const RobotPlacement stand{s.x, s.y, s.yaw, s.torso, kRemovalHeadPan, kRemovalHeadTilt};
  const RobotPlacement backed{b.x, b.y, b.yaw, b.torso, kRemovalHeadPan, kRemovalHeadTilt};
  const Eigen::Vector3d slot = SideTableSlot(removed_count_);
  const int c = domain_.objects[static_cast<size_t>(o)].container;
  return TravelSeconds(robot_at_, stand) + 2.0 * std::hypot(slot.x() - backed.x, slot.y() - backed.y) / kBaseSpeed +
         TravelSeconds(backed, look_placements_[static_cast<size_t>(c)]);
}

double MujocoWorld::ArmRemovalSeconds(int o, const RemovalPlan& plan) const {
  const double dt = model_->opt.timestep;
  const auto simulated = [&](double seconds) { return StepsFor(seconds, dt) * dt; };
  const ArmManipulator& arm = *ArmFor(plan).arm;
  return ArmDrivingSeconds(o, plan) + simulated(arm.Timed(Joined(plan.to_pregrasp, plan.approach)).duration()) +
         (plan.grasp.straddle ? simulated(kCloseSeconds) : 0.0) +
         simulated(arm.Timed(plan.lift).duration()) + simulated(plan.base_retreat / kBaseRetreatSpeed) +
         simulated(arm.Timed(plan.to_home).duration());
}

void MujocoWorld::DriveRobot() {
  mjData* d = data_.get();
  for (size_t j = 0; j < robot_qpos_.size(); ++j) {
    d->qpos[robot_qpos_[j]] = drive_qpos_[j];
    d->qvel[robot_dof_[j]] = drive_qvel_[j];
    // The servos aim where the joints are driven, so they add no force of their own to the contacts.
    if (robot_actuator_[j] >= 0) d->ctrl[robot_actuator_[j]] = drive_qpos_[j];
  }
  if (carried_ < 0 || active_arm_ == nullptr) return;
  // The held object where the tool has it now, moving as the tool moves.
  mj_kinematics(model_.get(), d);
  const ArmInModel& arm = active_arm_->arm->arm();
  const ToolPose tool = ToolPoseIn(d, arm);
  const int q = qpos_of_object_[static_cast<size_t>(carried_)], v = dof_of_object_[static_cast<size_t>(carried_)];
  const Eigen::Vector3d p = tool.position + tool.rotation * carried_pos_;
  double quat[4], turn[3];
  mju_mulQuat(quat, d->xquat + 4 * arm.tool_body, carried_quat_.data());
  const double dt = model_->opt.timestep;
  Eigen::Map<Eigen::Vector3d>(d->qvel + v) = (p - Eigen::Map<const Eigen::Vector3d>(d->qpos + q)) / dt;
  mju_subQuat(turn, quat, d->qpos + q + 3);  // the turn from the last pose to this one, in the body's frame
  for (int a = 0; a < 3; ++a) d->qvel[v + 3 + a] = turn[a] / dt;
  Eigen::Map<Eigen::Vector3d>(d->qpos + q) = p;
  std::copy(quat, quat + 4, d->qpos + q + 3);
}

void MujocoWorld::Carry(int o) {
  mjModel* m = model_.get();
  if (carried_ >= 0) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (object_of_geom_[static_cast<size_t>(g)] == carried_) m->geom_conaffinity[g] = geom_conaffinity_[static_cast<size_t>(g)];
    }
  }
  carried_ = o;
  if (o < 0) return;
  mj_kinematics(m, data_.get());
  const ArmInModel& arm = active_arm_->arm->arm();
  const ToolPose tool = ToolPoseIn(data_.get(), arm);
  const int body = mj_name2id(m, mjOBJ_BODY, ("object_" + std::to_string(o)).c_str());
  carried_pos_ = tool.rotation.transpose() * (Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body) - tool.position);
  double inverse[4];
  mju_negQuat(inverse, data_->xquat + 4 * arm.tool_body);
  mju_mulQuat(carried_quat_.data(), inverse, data_->xquat + 4 * body);
  for (int g = 0; g < m->ngeom; ++g) {
    if (object_of_geom_[static_cast<size_t>(g)] == o) m->geom_conaffinity[g] &= ~kRobotBit;
  }
}

bool MujocoWorld::ArmHitsFixed(std::string* why) const {
  const mjModel* m = model_.get();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist > -kFixedPenetration) continue;
    for (const auto& [mover, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      const bool moving = robot_geom_[static_cast<size_t>(mover)] ||
                          (carried_ >= 0 && object_of_geom_[static_cast<size_t>(mover)] == carried_);
      const int other_body = m->geom_bodyid[other];
      if (!moving || m->body_weldid[other_body] != 0) continue;  // fixed: welded to the world
      *why = std::string(BodyName(m, m->geom_bodyid[mover])) + " went " +
             std::to_string(static_cast<int>(std::round(-c.dist * 1000))) + " mm into " + BodyName(m, other_body);
      return true;
    }
  }
  return false;
}

bool MujocoWorld::RunArm(const Trajectory& t, std::string* why) {
  const ArmInModel& arm = active_arm_->arm->arm();
  const double dt = model_->opt.timestep;
  const int steps = StepsFor(t.duration(), dt);
  for (int k = 1; k <= steps; ++k) {
    const Eigen::VectorXd q = t.Position(k * dt), qd = t.Velocity(k * dt);
    for (int i = 0; i < arm.chain.dof(); ++i) {
      const size_t j = active_arm_->joints[static_cast<size_t>(i)];
      drive_qpos_[j] = q[i];
      drive_qvel_[j] = qd[i];
    }
    StepPhysics();
    if (ArmHitsFixed(why)) return false;
  }
  return true;
}

Refusal MujocoWorld::ArmRemove(int o, const RemovalPlan& plan, std::string* why, double* disturbance) {
  mj_copyData(undo_.get(), model_.get(), data_.get());
  const DomainObject& object = domain_.objects[static_cast<size_t>(o)];
  HoldStillAllBut(object.container, o);
  struct Restore {
    MujocoWorld& world;
    ~Restore() {  // also when the physics fails mid-removal
      world.driving_ = false;
      world.Carry(-1);
      world.ReleaseHeld();
    }
  } restore{*this};
  const std::vector<Eigen::Vector3d> start = ObjectPositions();
  const int q = qpos_of_object_[static_cast<size_t>(o)];
  const Eigen::Vector4d quat(data_->qpos + q + 3);
  const double above_floor = data_->qpos[q + 2] - ContainerOrigin(object.container).z();
  // The robot at its stand, the arm tucked, everything at rest; from here on it is driven.
  active_arm_ = &ArmFor(plan);
  const ArmManipulator& arm = *active_arm_->arm;
  arm.SetStand(data_.get(), plan.stand, true);
  arm.SetFingers(data_.get(), plan.grasp.opening, true);
  arm.arm().Set(data_.get(), arm.home(), true);
  mj_forward(model_.get(), data_.get());
  drive_qpos_.resize(robot_qpos_.size());
  drive_qvel_.assign(robot_dof_.size(), 0.0);
  for (size_t j = 0; j < robot_qpos_.size(); ++j) drive_qpos_[j] = data_->qpos[robot_qpos_[j]];
  driving_ = true;
  const auto fail = [&](Refusal refusal, const std::string& what) {
    *why = what;
    driving_ = false;
    Carry(-1);
    ReleaseHeld();
    mj_copyData(data_.get(), model_.get(), undo_.get());
    return refusal;
  };
  std::string hit;
  if (!RunArm(arm.Timed(Joined(plan.to_pregrasp, plan.approach)), &hit)) return fail(Refusal::kArmCollision, "reaching in, " + hit);
  // Measured from where the object stood when the removal was planned: the grasp closes there.
  const double slip = (Eigen::Vector3d(data_->qpos + q) - plans_[o].object_at).norm();
  if (slip > kGraspSlip) {
    return fail(Refusal::kDropped, "the gripper pushed the object " + std::to_string(static_cast<int>(std::round(slip * 1000))) +
                                       " mm away before it could hold it");
  }
  if (plan.grasp.straddle) {  // the fingers close on its sides, stopping 2 mm short of pressing into them
    const Box3 box = CurrentBox(o);
    const double closed = std::min(arm.arm().finger_open, 0.5 * (box.max[0] - box.min[0]) + kFingerHalfWidth + 0.002);
    const std::vector<size_t>& fingers = active_arm_->fingers;
    const int steps = StepsFor(kCloseSeconds, model_->opt.timestep);
    const double from = plan.grasp.opening;
    for (size_t j = 0; j < drive_qvel_.size(); ++j) drive_qvel_[j] = 0.0;
    for (int k = 1; k <= steps; ++k) {
      for (size_t j : fingers) {
        drive_qpos_[j] = from + (closed - from) * k / steps;
        drive_qvel_[j] = (closed - from) / kCloseSeconds;
      }
      StepPhysics();
    }
    for (size_t j : fingers) drive_qvel_[j] = 0.0;
  }
  Carry(o);
  if (!RunArm(arm.Timed(plan.lift), &hit)) return fail(Refusal::kArmCollision, "lifting, " + hit);
  // Out of the opening: the base backs up, the arm holding the object still.
  const double dt = model_->opt.timestep;
  const size_t x = base_x_drive_index_, y = base_y_drive_index_;
  const int steps = StepsFor(plan.base_retreat / kBaseRetreatSpeed, dt);
  drive_qvel_[x] = kBaseRetreatSpeed * plan.retreat_direction.x();
  drive_qvel_[y] = kBaseRetreatSpeed * plan.retreat_direction.y();
  for (int k = 1; k <= steps; ++k) {
    const StandPose at = plan.Behind(std::min(plan.base_retreat, kBaseRetreatSpeed * k * dt));
    drive_qpos_[x] = at.x;
    drive_qpos_[y] = at.y;
    StepPhysics();
    if (ArmHitsFixed(&hit)) return fail(Refusal::kArmCollision, "backing out, " + hit);
  }
  drive_qvel_[x] = drive_qvel_[y] = 0.0;
  const StandPose backed = plan.Behind(plan.base_retreat);
  drive_qpos_[x] = backed.x;
  drive_qpos_[y] = backed.y;
  Carry(-1);
  // Carried to the side table (the drive there and back is charged, not simulated) and put down as it stood.
  PutOnSideTable(o, above_floor, quat);
  if (!RunArm(arm.Timed(plan.to_home), &hit)) return fail(Refusal::kArmCollision, "tucking the arm, " + hit);
  Simulate(static_cast<int>(options_.settle_seconds / dt));
  *disturbance = LargestDisplacement(start, o);
  return Refusal::kNone;
}

bool MujocoWorld::ArmRemovalStep(int o, StepResult* result) {
  const CachedPlan& cached = CachedPlanFor(o);
  const RemovalPlan& plan = cached.plan;
  const double planning = std::exchange(arm_planning_pending_, 0.0);
  const auto refuse = [&](Refusal kind, const std::string& text) {
    *result = StepResult::Refused(kind, "remove: " + text);
    result->info.arm_planning_s = planning;
    result->info.sim_time = data_->time;
    return false;
  };
  // The planner's failure as the world's refusal; kNotPlanned cannot reach here (a pr2-arm world has its arms).
  if (!plan.ok()) return refuse(plan.status == RemovalPlanStatus::kNoPath ? Refusal::kNoPath : Refusal::kNoIk, plan.why);
  if (cached.executed != Refusal::kNone) return refuse(cached.executed, cached.executed_why);
  const double estimate = ArmRemovalSeconds(o, plan), driving = ArmDrivingSeconds(o, plan);
  const double start = data_->time;
  std::string why;
  const Refusal refusal = ArmRemove(o, plan, &why, &result->info.disturbance_m);
  if (refusal != Refusal::kNone) {
    // The same scene gives the same plan and the same failure: it is kept, so asking again is refused at once.
    plans_[o].executed = refusal;
    plans_[o].executed_why = why;
    return refuse(refusal, why);
  }
  const double dt = model_->opt.timestep;
  const double settle = static_cast<int>(options_.settle_seconds / dt) * dt;
  // The executed duration: what the physics ran of the motion, and the drives charged but not simulated.
  result->cost = driving + (data_->time - start - settle);
  result->info.motion_s = result->cost;
  result->info.arm_planning_s = planning;
  result->info.extras["arm_cost_estimate_s"] = estimate;  // what ActionCost said before the removal
  return true;
}

}  // namespace rummage
