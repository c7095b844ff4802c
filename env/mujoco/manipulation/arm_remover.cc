#include "env/mujoco/manipulation/arm_remover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "env/mujoco/physics_health.h"
#include "env/mujoco/scene_mjcf.h"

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

ArmRemover::ArmRemover(ScenePhysics& physics, RobotRig& rig, const MujocoWorldOptions& options)
    : physics_(physics),
      rig_(rig),
      travel_(rig, options.robot_urdf, static_cast<int>(physics.domain().containers.size())),
      settle_seconds_(options.settle_seconds) {
  SceneOptions scene;
  scene.robot_mjcf = options.robot_mjcf;
  if (!scene.robot_mjcf.empty()) robot_alone_ = LoadMjcfString(RobotKinematicsMjcf(scene), "the robot alone");
  for (const std::string& side : options.ArmSides()) {
    ArmOptions arm = options.arm;
    arm.urdf = options.robot_urdf;
    arm.side = side;
    // Each arm's checker copies the model as it is now: the other arm is robot to it, tucked where the world has it.
    arms_.push_back({std::make_unique<ArmManipulator>(physics_.model(), arm, robot_alone_.get()), {}, {}});
  }
  const mjModel* m = physics_.model();
  robot_geom_.assign(static_cast<size_t>(m->ngeom), 0);
  std::vector<uint8_t> robot_body(static_cast<size_t>(m->nbody), 0);
  for (int b : arms_.front().arm->arm().robot_bodies) robot_body[static_cast<size_t>(b)] = 1;
  for (int g = 0; g < m->ngeom; ++g) {
    if (robot_body[static_cast<size_t>(m->geom_bodyid[g])]) {
      robot_geom_[static_cast<size_t>(g)] = 1;
      physics_.SetContactBits(g, kRobotBit, 0);
    } else if (m->geom_type[g] != mjGEOM_PLANE) {
      physics_.SetContactBits(g, m->geom_contype[g], m->geom_conaffinity[g] | kRobotBit);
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
  base_x_drive_index_ = drive_index(m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "base_x")]);
  base_y_drive_index_ = drive_index(m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "base_y")]);
  undo_.reset(mj_makeData(m));
}

void ArmRemover::Reset(uint64_t seed) {
  seed_ = seed;
  plans_.clear();
  arm_planning_pending_ = 0.0;
  time_guard_pending_ = 0;
  robot_at_ = rig_.PlacementNow();
}

double ArmRemover::LookCost(int c) const { return travel_.Seconds(robot_at_, travel_.LookPlacement(c)); }

void ArmRemover::Looked(int c, StepInfo* info) {
  info->motion_s = LookCost(c);
  robot_at_ = travel_.LookPlacement(c);
  // Plans made for cost queries since the last step: a look reports their guard warnings too, so none is lost when
  // the next step is not a removal.
  if (time_guard_pending_ > 0) info->physics_warnings[kArmTimeGuardWarning] += std::exchange(time_guard_pending_, 0);
}

double ArmRemover::Cost(int o) const {
  if (physics_.IsRemoved(o)) return 0.0;
  const CachedPlan& cached = CachedPlanFor(o);
  return cached.plan.ok() && cached.executed == Refusal::kNone ? ArmRemovalSeconds(o, cached.plan)
                                                               : std::numeric_limits<double>::infinity();
}

const ArmRemover::CachedPlan& ArmRemover::CachedPlanFor(int o) const {
  CachedPlan& cached = plans_[o];
  if (cached.scene == physics_.NumRemoved()) return cached;
  const DomainObject& object = physics_.domain().objects[static_cast<size_t>(o)];
  // Its own seed per object and scene, so a plan does not depend on which plans were asked for before.
  const uint64_t seed = seed_ * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(o) * 1315423911ULL +
                        static_cast<uint64_t>(physics_.NumRemoved());
  std::vector<ArmManipulator*> arms;
  for (const ArmDrive& drive : arms_) arms.push_back(drive.arm.get());
  double planning = 0.0;
  cached.plan = PlanRemovalWithFirstArm(arms, physics_.data(), physics_.ObjectBody(o), physics_.CurrentBox(o), physics_.frame(object.container),
                                        physics_.domain().containers[static_cast<size_t>(object.container)].interior, seed, &planning);
  arm_planning_pending_ += planning;
  time_guard_pending_ += cached.plan.time_guard_hits;
  cached.executed = Refusal::kNone;
  cached.executed_why.clear();
  cached.scene = physics_.NumRemoved();
  cached.object_at = Eigen::Vector3d(physics_.data()->qpos + physics_.ObjectQpos(o));
  return cached;
}

const ArmRemover::ArmDrive& ArmRemover::ArmFor(const RemovalPlan& plan) const {
  for (const ArmDrive& drive : arms_) {
    if (drive.arm->options().side == plan.side) return drive;
  }
  return arms_.front();  // a refused plan of no arm's: nothing runs
}

double ArmRemover::ArmDrivingSeconds(int o, const RemovalPlan& plan) const {
  const StandPose& s = plan.stand;
  const StandPose b = plan.Behind(plan.base_retreat);
  const RobotPlacement stand{s.x, s.y, s.yaw, s.torso, kRemovalHeadPan, kRemovalHeadTilt};
  const RobotPlacement backed{b.x, b.y, b.yaw, b.torso, kRemovalHeadPan, kRemovalHeadTilt};
  const Eigen::Vector3d slot = SideTableSlot(physics_.NumRemoved());
  const int c = physics_.domain().objects[static_cast<size_t>(o)].container;
  return travel_.Seconds(robot_at_, stand) + 2.0 * std::hypot(slot.x() - backed.x, slot.y() - backed.y) / kBaseSpeed +
         travel_.Seconds(backed, travel_.LookPlacement(c));
}

double ArmRemover::ArmRemovalSeconds(int o, const RemovalPlan& plan) const {
  const double dt = physics_.timestep();
  const auto simulated = [&](double seconds) { return StepsFor(seconds, dt) * dt; };
  const ArmManipulator& arm = *ArmFor(plan).arm;
  return ArmDrivingSeconds(o, plan) + simulated(arm.Timed(Joined(plan.to_pregrasp, plan.approach)).duration()) +
         (plan.grasp.straddle ? simulated(kCloseSeconds) : 0.0) +
         simulated(arm.Timed(plan.lift).duration()) + simulated(plan.base_retreat / kBaseRetreatSpeed) +
         simulated(arm.Timed(plan.to_home).duration());
}

void ArmRemover::DriveRobot() {
  mjData* d = physics_.data();
  for (size_t j = 0; j < robot_qpos_.size(); ++j) {
    d->qpos[robot_qpos_[j]] = drive_qpos_[j];
    d->qvel[robot_dof_[j]] = drive_qvel_[j];
    // The servos aim where the joints are driven, so they add no force of their own to the contacts.
    if (robot_actuator_[j] >= 0) d->ctrl[robot_actuator_[j]] = drive_qpos_[j];
  }
  if (carried_ < 0 || active_arm_ == nullptr) return;
  // The held object where the tool has it now, moving as the tool moves.
  mj_kinematics(physics_.model(), d);
  const ArmInModel& arm = active_arm_->arm->arm();
  const ToolPose tool = ToolPoseIn(d, arm);
  const int q = physics_.ObjectQpos(carried_), v = physics_.ObjectDof(carried_);
  const Eigen::Vector3d p = tool.position + tool.rotation * carried_pos_;
  double quat[4], turn[3];
  mju_mulQuat(quat, d->xquat + 4 * arm.tool_body, carried_quat_.data());
  const double dt = physics_.timestep();
  Eigen::Map<Eigen::Vector3d>(d->qvel + v) = (p - Eigen::Map<const Eigen::Vector3d>(d->qpos + q)) / dt;
  mju_subQuat(turn, quat, d->qpos + q + 3);  // the turn from the last pose to this one, in the body's frame
  for (int a = 0; a < 3; ++a) d->qvel[v + 3 + a] = turn[a] / dt;
  Eigen::Map<Eigen::Vector3d>(d->qpos + q) = p;
  std::copy(quat, quat + 4, d->qpos + q + 3);
}

void ArmRemover::Carry(int o) {
  mjModel* m = physics_.model();
  if (carried_ >= 0) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (physics_.ObjectOfGeom(g) == carried_) physics_.RestoreConaffinity(g);
    }
  }
  carried_ = o;
  if (o < 0) return;
  mj_kinematics(m, physics_.data());
  const ArmInModel& arm = active_arm_->arm->arm();
  const ToolPose tool = ToolPoseIn(physics_.data(), arm);
  const int body = physics_.ObjectBody(o);
  carried_pos_ = tool.rotation.transpose() * (Eigen::Map<const Eigen::Vector3d>(physics_.data()->xpos + 3 * body) - tool.position);
  double inverse[4];
  mju_negQuat(inverse, physics_.data()->xquat + 4 * arm.tool_body);
  mju_mulQuat(carried_quat_.data(), inverse, physics_.data()->xquat + 4 * body);
  for (int g = 0; g < m->ngeom; ++g) {
    if (physics_.ObjectOfGeom(g) == o) m->geom_conaffinity[g] &= ~kRobotBit;
  }
}

bool ArmRemover::ArmHitsFixed(std::string* why) const {
  const mjModel* m = physics_.model();
  for (int i = 0; i < physics_.data()->ncon; ++i) {
    const mjContact& c = physics_.data()->contact[i];
    if (c.dist > -kFixedPenetration) continue;
    for (const auto& [mover, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      const bool moving = robot_geom_[static_cast<size_t>(mover)] ||
                          (carried_ >= 0 && physics_.ObjectOfGeom(mover) == carried_);
      const int other_body = m->geom_bodyid[other];
      if (!moving || m->body_weldid[other_body] != 0) continue;  // fixed: welded to the world
      *why = std::string(BodyName(m, m->geom_bodyid[mover])) + " went " +
             std::to_string(static_cast<int>(std::round(-c.dist * 1000))) + " mm into " + BodyName(m, other_body);
      return true;
    }
  }
  return false;
}

bool ArmRemover::RunArm(const Trajectory& t, std::string* why) {
  const ArmInModel& arm = active_arm_->arm->arm();
  const double dt = physics_.timestep();
  const int steps = StepsFor(t.duration(), dt);
  for (int k = 1; k <= steps; ++k) {
    const Eigen::VectorXd q = t.Position(k * dt), qd = t.Velocity(k * dt);
    for (int i = 0; i < arm.chain.dof(); ++i) {
      const size_t j = active_arm_->joints[static_cast<size_t>(i)];
      drive_qpos_[j] = q[i];
      drive_qvel_[j] = qd[i];
    }
    physics_.Step();
    if (ArmHitsFixed(why)) return false;
  }
  return true;
}

Refusal ArmRemover::Execute(int o, const RemovalPlan& plan, std::string* why, double* disturbance) {
  mj_copyData(undo_.get(), physics_.model(), physics_.data());
  const DomainObject& object = physics_.domain().objects[static_cast<size_t>(o)];
  physics_.HoldStillAllBut(object.container, o);
  struct Restore {
    ArmRemover& remover;
    ~Restore() {  // also when the physics fails mid-removal
      remover.physics_.SetDriver(nullptr);
      remover.Carry(-1);
      remover.physics_.ReleaseHeld();
      remover.active_arm_ = nullptr;
    }
  } restore{*this};
  const std::vector<Eigen::Vector3d> start = physics_.ObjectPositions();
  const int q = physics_.ObjectQpos(o);
  const Eigen::Vector4d quat(physics_.data()->qpos + q + 3);
  const double above_floor = physics_.data()->qpos[q + 2] - physics_.frame(object.container).origin.z();
  // The robot at its stand, the arm tucked, everything at rest; from here on it is driven.
  active_arm_ = &ArmFor(plan);
  const ArmManipulator& arm = *active_arm_->arm;
  arm.SetStand(physics_.data(), plan.stand, true);
  arm.SetFingers(physics_.data(), plan.grasp.opening, true);
  arm.arm().Set(physics_.data(), arm.home(), true);
  mj_forward(physics_.model(), physics_.data());
  drive_qpos_.resize(robot_qpos_.size());
  drive_qvel_.assign(robot_dof_.size(), 0.0);
  for (size_t j = 0; j < robot_qpos_.size(); ++j) drive_qpos_[j] = physics_.data()->qpos[robot_qpos_[j]];
  physics_.SetDriver([this] { DriveRobot(); });
  const auto fail = [&](Refusal refusal, const std::string& what) {
    // A failure because the simulation diverged (MuJoCo reset its data, so the object was "dropped" or the arm
    // "hit" something) is no refusal: putting the world back would hide it. The step ends as unstable, with the
    // engine's warnings left to count (MujocoWorld::Step).
    const mjData* now = physics_.data();
    for (int k : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
      if (now->warning[k].number != undo_->warning[k].number || now->time < undo_->time) {
        throw PhysicsError("the simulation diverged while the arm removed object " + std::to_string(o) + " (" + what + ")");
      }
    }
    *why = what;
    physics_.SetDriver(nullptr);
    Carry(-1);
    physics_.ReleaseHeld();
    mj_copyData(physics_.data(), physics_.model(), undo_.get());
    return refusal;
  };
  std::string hit;
  if (!RunArm(arm.Timed(Joined(plan.to_pregrasp, plan.approach)), &hit)) return fail(Refusal::kArmCollision, "reaching in, " + hit);
  // Measured from where the object stood when the removal was planned: the grasp closes there.
  const double slip = (Eigen::Vector3d(physics_.data()->qpos + q) - plans_[o].object_at).norm();
  if (slip > kGraspSlip) {
    return fail(Refusal::kDropped, "the gripper pushed the object " + std::to_string(static_cast<int>(std::round(slip * 1000))) +
                                       " mm away before it could hold it");
  }
  if (plan.grasp.straddle) {  // the fingers close on its sides, stopping 2 mm short of pressing into them
    const Box3 box = physics_.CurrentBox(o);
    const double closed = std::min(arm.arm().finger_open, 0.5 * (box.max[0] - box.min[0]) + kFingerHalfWidth + 0.002);
    const std::vector<size_t>& fingers = active_arm_->fingers;
    const int steps = StepsFor(kCloseSeconds, physics_.timestep());
    const double from = plan.grasp.opening;
    for (size_t j = 0; j < drive_qvel_.size(); ++j) drive_qvel_[j] = 0.0;
    for (int k = 1; k <= steps; ++k) {
      for (size_t j : fingers) {
        drive_qpos_[j] = from + (closed - from) * k / steps;
        drive_qvel_[j] = (closed - from) / kCloseSeconds;
      }
      physics_.Step();
    }
    for (size_t j : fingers) drive_qvel_[j] = 0.0;
  }
  Carry(o);
  if (!RunArm(arm.Timed(plan.lift), &hit)) return fail(Refusal::kArmCollision, "lifting, " + hit);
  // Out of the opening: the base backs up, the arm holding the object still.
  const double dt = physics_.timestep();
  const size_t x = base_x_drive_index_, y = base_y_drive_index_;
  const int steps = StepsFor(plan.base_retreat / kBaseRetreatSpeed, dt);
  drive_qvel_[x] = kBaseRetreatSpeed * plan.retreat_direction.x();
  drive_qvel_[y] = kBaseRetreatSpeed * plan.retreat_direction.y();
  for (int k = 1; k <= steps; ++k) {
    const StandPose at = plan.Behind(std::min(plan.base_retreat, kBaseRetreatSpeed * k * dt));
    drive_qpos_[x] = at.x;
    drive_qpos_[y] = at.y;
    physics_.Step();
    if (ArmHitsFixed(&hit)) return fail(Refusal::kArmCollision, "backing out, " + hit);
  }
  drive_qvel_[x] = drive_qvel_[y] = 0.0;
  const StandPose backed = plan.Behind(plan.base_retreat);
  drive_qpos_[x] = backed.x;
  drive_qpos_[y] = backed.y;
  Carry(-1);
  // Carried to the side table (the drive there and back is charged, not simulated) and put down as it stood.
  physics_.PutOnSideTable(o, above_floor, quat);
  if (!RunArm(arm.Timed(plan.to_home), &hit)) return fail(Refusal::kArmCollision, "tucking the arm, " + hit);
  physics_.Simulate(physics_.SettleSteps(settle_seconds_));
  *disturbance = physics_.LargestDisplacement(start, o);
  return Refusal::kNone;
}

bool ArmRemover::Remove(int o, StepResult* result) {
  const CachedPlan& cached = CachedPlanFor(o);
  const RemovalPlan& plan = cached.plan;
  const double planning = std::exchange(arm_planning_pending_, 0.0);
  const int guard_hits = std::exchange(time_guard_pending_, 0);
  // A plan the wall-clock guard cut short depends on the machine's speed: the record carries it as a warning.
  const auto warn = [guard_hits](StepInfo* info) {
    if (guard_hits > 0) info->physics_warnings[kArmTimeGuardWarning] += guard_hits;
  };
  const auto refuse = [&](Refusal kind, const std::string& text) {
    *result = StepResult::Refused(kind, "remove object " + std::to_string(o) + ": " + text);
    result->info.arm_planning_s = planning;
    warn(&result->info);
    result->info.sim_time = physics_.data()->time;
    return false;
  };
  // The planner's failure as the world's refusal; kNotPlanned cannot reach here (a pr2-arm world has its arms).
  if (!plan.ok()) return refuse(plan.status == RemovalPlanStatus::kNoPath ? Refusal::kNoPath : Refusal::kNoIk, plan.why);
  if (cached.executed != Refusal::kNone) return refuse(cached.executed, cached.executed_why);
  const double estimate = ArmRemovalSeconds(o, plan), driving = ArmDrivingSeconds(o, plan);
  const double start = physics_.data()->time;
  std::string why;
  const Refusal refusal = Execute(o, plan, &why, &result->info.disturbance_m);
  if (refusal != Refusal::kNone) {
    // The same scene gives the same plan and the same failure: it is kept, so asking again is refused at once.
    plans_[o].executed = refusal;
    plans_[o].executed_why = why;
    return refuse(refusal, why);
  }
  const double dt = physics_.timestep();
  const double settle = physics_.SettleSteps(settle_seconds_) * dt;
  // The executed duration: what the physics ran of the motion, and the drives charged but not simulated.
  result->cost = driving + (physics_.data()->time - start - settle);
  result->info.motion_s = result->cost;
  result->info.arm_planning_s = planning;
  warn(&result->info);
  result->info.extras["arm_cost_estimate_s"] = estimate;  // what Cost said before the removal
  robot_at_ = travel_.LookPlacement(physics_.domain().objects[static_cast<size_t>(o)].container);  // it looks again
  return true;
}

}  // namespace rummage
