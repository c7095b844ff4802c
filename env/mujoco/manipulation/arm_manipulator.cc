#include "env/mujoco/manipulation/arm_manipulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/random.h"

namespace rummage {
namespace {

// The tucked arm of the looks (MujocoWorld::PoseRobotToLookAt): shoulder panned out, elbow folded.
Eigen::VectorXd Tucked(const ArmChain& chain, double side) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const std::string& name = chain.joints[static_cast<size_t>(i)].name;
    if (name.find("shoulder_pan") != std::string::npos) q[i] = kTuckedShoulderPan * side;
    if (name.find("elbow_flex") != std::string::npos) q[i] = kTuckedElbowFlex;
  }
  return chain.Clamp(q);
}

int Joint(const mjModel* m, const std::string& name, const std::string& source) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0) throw InputError(source, "joint " + name, "the robot has no such joint (arm removals need it)");
  return id;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::optional<OptionProblem> ArmOptions::Problem() const {
  if (side != "r" && side != "l") return OptionProblem{"side", "side must be \"r\" or \"l\""};
  if (!(max_acceleration > 0.0 && max_acceleration <= 100.0)) {
    return OptionProblem{"max_acceleration", "max_acceleration must be in (0, 100]"};
  }
  if (!(clearance >= 0.0 && clearance <= 0.05)) return OptionProblem{"clearance", "clearance must be in [0, 0.05] metres"};
  if (std::optional<OptionProblem> problem = planner.Problem()) return OptionProblem{"planner." + problem->key, problem->message};
  return std::nullopt;
}

namespace {

const ArmOptions& Checked(const ArmOptions& options) {
  if (std::optional<OptionProblem> problem = options.Problem()) {
    throw InputError(options.source, problem->key, problem->message);
  }
  return options;
}

}  // namespace

ArmManipulator::ArmManipulator(const mjModel* world, const ArmOptions& options, const mjModel* robot_alone)
    : options_(Checked(options)),
      checker_(world,
               BindArm(world, ReadArmChain(options.urdf, "torso_lift_link", options.side + "_gripper_tool_frame"),
                       "base_footprint", options.source),
               options.clearance) {
  base_x_ = Joint(world, "base_x", options_.source);
  base_y_ = Joint(world, "base_y", options_.source);
  base_yaw_ = Joint(world, "base_yaw", options_.source);
  torso_ = Joint(world, "torso_lift_joint", options_.source);
  torso_max_ = world->jnt_range[2 * torso_ + 1];
  head_pan_ = mj_name2id(world, mjOBJ_JOINT, "head_pan_joint");
  head_tilt_ = mj_name2id(world, mjOBJ_JOINT, "head_tilt_joint");
  home_ = Tucked(arm().chain, options_.side == "l" ? 1.0 : -1.0);
  elbow_body_ = mj_name2id(world, mjOBJ_BODY, (options_.side + "_elbow_flex_link").c_str());
  // Each finger travels finger_open from the middle; the fingers are 1 cm thick.
  finger_gap_ = 2.0 * arm().finger_open - 0.01;
  planner_ = std::make_unique<JointSpacePlanner>(
      arm().chain, [this](const Eigen::VectorXd& q) { return checker_.Valid(q); }, options_.planner, options_.source);
  if (robot_alone != nullptr) {
    RobotAlone alone;
    alone.model = robot_alone;
    alone.data.reset(mj_makeData(robot_alone));
    alone.arm = BindArm(robot_alone, arm().chain, "base_footprint", options_.source);
    for (int j = 0; j < robot_alone->njnt; ++j) {
      const char* name = mj_id2name(robot_alone, mjOBJ_JOINT, j);
      const int in_world = name != nullptr ? mj_name2id(world, mjOBJ_JOINT, name) : -1;
      if (in_world < 0 || robot_alone->jnt_type[j] != world->jnt_type[in_world]) {
        throw std::logic_error(std::string("ArmManipulator: the robot-alone model's joint ") + (name ? name : "?") +
                               " is not the scene's");
      }
      const int width = robot_alone->jnt_type[j] == mjJNT_FREE ? 7 : robot_alone->jnt_type[j] == mjJNT_BALL ? 4 : 1;
      for (int k = 0; k < width; ++k) {
        alone.qpos.emplace_back(robot_alone->jnt_qposadr[j] + k, world->jnt_qposadr[in_world] + k);
      }
    }
    alone.elbow_body = mj_name2id(robot_alone, mjOBJ_BODY, (options_.side + "_elbow_flex_link").c_str());
    alone_ = std::move(alone);
  }
}

IkResult ArmManipulator::Ik(const ToolPose& goal, const std::vector<Eigen::VectorXd>& seeds, IkSettings settings,
                            const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const mjModel* m = checker_.model();
  mjData* d = checker_.data();
  if (!alone_) return SolveIk(m, d, arm(), goal, seeds, settings, accept);
  for (const auto& [to, from] : alone_->qpos) alone_->data->qpos[to] = d->qpos[from];
  if (settings.raise_body >= 0) {
    if (settings.raise_body != elbow_body_) throw std::logic_error("ArmManipulator::Ik: raise only the elbow");
    settings.raise_body = alone_->elbow_body;
  }
  const IkResult result = SolveIk(alone_->model, alone_->data.get(), alone_->arm, goal, seeds, settings, accept);
  arm().Set(d, alone_->arm.Get(alone_->data.get()));
  mj_kinematics(m, d);
  return result;
}

void ArmManipulator::SetStand(mjData* d, const StandPose& stand, bool ctrl) const {
  const mjModel* m = checker_.model();
  const std::pair<int, double> joints[] = {{base_x_, stand.x},         {base_y_, stand.y},
                                           {base_yaw_, stand.yaw},     {torso_, stand.torso},
                                           {head_pan_, kRemovalHeadPan}, {head_tilt_, kRemovalHeadTilt}};
  for (const auto& [joint, value] : joints) {
    if (joint < 0) continue;
    d->qpos[m->jnt_qposadr[joint]] = value;
    if (!ctrl) continue;
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, mj_id2name(m, mjOBJ_JOINT, joint));
    if (actuator >= 0) d->ctrl[actuator] = value;
  }
}

void ArmManipulator::SetFingers(mjData* d, double opening, bool ctrl) const {
  for (size_t i = 0; i < arm().finger_qpos.size(); ++i) {
    d->qpos[arm().finger_qpos[i]] = opening;
    if (ctrl) d->ctrl[arm().finger_actuator[i]] = opening;
  }
}

Trajectory ArmManipulator::Timed(const std::vector<Eigen::VectorXd>& waypoints) const {
  return Trajectory(waypoints, arm().chain.MaxVelocity(),
                    Eigen::VectorXd::Constant(arm().chain.dof(), options_.max_acceleration));
}

std::vector<StandPose> ArmManipulator::Stands(const Box3& box, const ContainerFrame& frame) const {
  // In the cupboard's frame: facing the opening (+y); the arm's shoulder (0.188 m to the side of the base centre)
  // in line with the object or a little inside; the base at least 0.40 m back from the opening (its front edge is
  // 0.325 m ahead of its centre); the shoulder (0.79 m up with the torso down) about 12 cm above the interior floor,
  // so that the arm can reach in level above the floor board, or as near that as the torso goes.
  const double side = options_.side == "l" ? -1.0 : 1.0;  // facing +y, the right arm is at +x
  const double cx = 0.5 * (box.min[0] + box.max[0]);
  // The set-back: the base's centre about 0.6 m behind the object's front face, where the arm reaches forward
  // without folding into the torso, and 0.1 m either side of that; never nearer the opening than 0.40 m.
  const double preferred = std::max(0.40, 0.60 - box.min[1]);
  std::vector<double> backs{preferred, preferred + 0.10};
  if (preferred - 0.10 >= 0.40 - 1e-9) backs.push_back(preferred - 0.10);
  std::vector<StandPose> stands;
  for (const double above : {0.12, 0.20}) {
    const double torso = std::clamp(frame.origin.z() + above - 0.79, 0.0, torso_max_);
    for (const double back : backs) {
      for (const double lateral : {0.188, 0.10, 0.28}) {
        const Eigen::Vector3d base = frame.ToWorld(Eigen::Vector3d(cx - side * lateral, -back, 0.0));
        stands.push_back({base.x(), base.y(), frame.InwardHeading(), torso});
      }
    }
  }
  return stands;
}

std::vector<Eigen::VectorXd> ArmManipulator::IkSeeds(uint64_t seed) const {
  const ArmChain& chain = arm().chain;
  std::vector<Eigen::VectorXd> seeds;
  // Reaching forward, the elbow raised: where the side grasps' solutions usually are.
  if (chain.dof() == 7) {
    Eigen::VectorXd forward(7);
    forward << 0.0, -0.3, 0.0, -1.0, 0.0, -0.5, 0.0;
    seeds.push_back(chain.Clamp(forward));
  }
  seeds.push_back(home_);
  Rng rng(seed);
  for (int k = 0; k < 6; ++k) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const ArmJoint& j = chain.joints[static_cast<size_t>(i)];
      q[i] = j.lower + rng.Uniform() * (j.upper - j.lower);
    }
    seeds.push_back(q);
  }
  return seeds;
}

std::vector<Eigen::VectorXd> ArmManipulator::Line(const Eigen::VectorXd& q, const ToolPose& to, int steps) {
  mjData* d = checker_.data();
  const mjModel* m = checker_.model();
  arm().Set(d, q);
  mj_kinematics(m, d);
  const ToolPose from = ToolPoseIn(d, arm());
  const Eigen::Quaterniond qa(from.rotation), qb(to.rotation);
  std::vector<Eigen::VectorXd> path{q};
  IkSettings tight;
  tight.max_step = 0.1;
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    ToolPose p;
    p.position = from.position + s * (to.position - from.position);
    p.rotation = qa.slerp(s, qb).toRotationMatrix();
    const IkResult ik = Ik(p, {path.back()}, tight);
    // Small steps only: a jump to another branch of the IK would leave the line between the checked points.
    if (!ik.ok || (ik.q - path.back()).cwiseAbs().maxCoeff() > 0.3 || !planner_->SegmentValid(path.back(), ik.q)) return {};
    path.push_back(ik.q);
  }
  return path;
}

PlanResult ArmManipulator::PlanPath(const mjData* world, const StandPose& stand, const Eigen::VectorXd& from,
                                    const Eigen::VectorXd& to, uint64_t seed) {
  SetCheckScene({world, stand, std::nullopt, 0.0});
  return planner_->Plan(arm().chain.Clamp(from), arm().chain.Clamp(to), seed);
}

void ArmManipulator::SetCheckScene(const CheckScene& scene) {
  checker_.Expect({});
  checker_.SyncScene(scene.world);
  SetStand(checker_.data(), scene.stand);
  if (scene.opening) SetFingers(checker_.data(), *scene.opening);
  if (scene.focus) checker_.Focus(*scene.focus);  // from where the robot now stands
}

// How far PlanRemoval's attempts got, and why grasps failed, for the refusal's text.
struct ArmManipulator::RemovalTally {
  int furthest = 0;                    // the last stage any attempt reached (kStages)
  int colliding = 0, unreachable = 0;  // grasp poses (at every stand) whose IK reached them but collided, or did not
  std::string hit;                     // the first such collision

  void Reached(int stage) { furthest = std::max(furthest, stage); }
  std::string Why() const {
    static const char* const kStages[] = {"the tucked arm at every stand", "an IK solution of a grasp",
                                          "an IK solution of its pregrasp", "the straight approach",
                                          "the lift", "a retreat out of the opening"};
    std::string why = furthest == 0 ? std::string("the tucked arm collides at every stand")
                                    : std::string("no grasp with ") + kStages[furthest] +
                                          " both reachable and collision-free";
    if (colliding + unreachable > 0) {
      why += " (grasp poses: " + std::to_string(colliding) + " reached but colliding" +
             (hit.empty() ? "" : ", e.g. " + hit) + "; " + std::to_string(unreachable) + " out of reach)";
    }
    return why;
  }
};

// What the stages of one removal's planning share.
struct ArmManipulator::RemovalInputs {
  const mjData* world = nullptr;  // the scene as the world has it
  int body = -1;                  // the object's
  double headroom = 0.0;          // between the object's top and the board above it
  double retreat = 0.0;           // how far the base backs up: the object's back face 3 cm out of the opening
  double held_size = 0.0;         // how far past the finger tips the held object reaches at most: its diagonal
  Eigen::Vector2d retreat_direction = Eigen::Vector2d(0.0, -1.0);
  std::vector<Eigen::VectorXd> seeds;  // for the grasp's IK
  IkSettings grasp_ik;
  uint64_t seed = 0;
};

std::vector<Grasp> ArmManipulator::GraspsInWorld(const Box3& box, const ContainerFrame& frame,
                                                 const std::array<double, 3>& interior) const {
  // The grasps are worked out in the cupboard's frame, then placed in the world.
  std::vector<Grasp> grasps = SideGrasps(box, Eigen::Vector3d::Zero(), Eigen::Vector3d(interior[0], interior[1], interior[2]),
                                         finger_gap_);
  const Eigen::Matrix3d turn = frame.Rotation();
  for (Grasp& g : grasps) {
    for (ToolPose* pose : {&g.grasp, &g.pregrasp}) {
      pose->position = frame.ToWorld(pose->position);
      pose->rotation = turn * pose->rotation;
    }
  }
  return grasps;
}

bool ArmManipulator::StandFits(const RemovalInputs& in, const StandPose& stand) {
  // Out of the checks: what the arm cannot reach from here, holding the object, the base backed up.
  SetCheckScene({in.world, stand, std::nullopt, in.retreat + in.held_size});
  return checker_.Valid(home_);  // the tucked arm must fit where the robot stands
}

std::optional<Eigen::VectorXd> ArmManipulator::GraspIk(const RemovalInputs& in, const Grasp& g, RemovalTally* tally) {
  // Open to straddle the object; closed to press on its face (open fingers would reach past it into its
  // neighbours, which stand 1 mm away).
  SetFingers(checker_.data(), g.opening);
  // The grasp itself touches the object: it may be touched there and on the approach, not cut through.
  checker_.Expect({.touched = in.body});
  const IkResult at = Ik(g.grasp, in.seeds, in.grasp_ik, [this](const Eigen::VectorXd& q) { return checker_.Valid(q); });
  if (at.ok) return at.q;
  // Why, for the refusal's text: reached but colliding (what it hit), or out of reach.
  if (at.refused > 0) {
    ++tally->colliding;
    if (tally->hit.empty()) tally->hit = checker_.last_contact();
  } else {
    ++tally->unreachable;
  }
  return std::nullopt;
}

std::optional<Eigen::VectorXd> ArmManipulator::PregraspIk(const Grasp& g, const Eigen::VectorXd& at_grasp) {
  checker_.Expect({});
  const IkResult before = Ik(g.pregrasp, {at_grasp}, {}, [this](const Eigen::VectorXd& q) { return checker_.Valid(q); });
  if (!before.ok) return std::nullopt;
  return before.q;
}

std::vector<Eigen::VectorXd> ArmManipulator::Approach(const RemovalInputs& in, const Grasp& g,
                                                      const Eigen::VectorXd& at_pregrasp) {
  checker_.Expect({.touched = in.body});
  return Line(at_pregrasp, g.grasp, 8);
}

std::vector<Eigen::VectorXd> ArmManipulator::Lift(const RemovalInputs& in, const Eigen::VectorXd& at_grasp) {
  // Holding it: up by at most 1 cm (within the headroom), then straight out of the opening.
  const mjModel* m = checker_.model();
  mjData* d = checker_.data();
  arm().Set(d, at_grasp);
  mj_kinematics(m, d);
  checker_.Expect({.held = in.body});
  ToolPose lifted = ToolPoseIn(d, arm());
  lifted.position.z() += std::clamp(in.headroom - 0.002, 0.0, 0.01);
  std::vector<Eigen::VectorXd> out = Line(at_grasp, lifted, 2);
  if (out.empty()) checker_.Expect({});
  return out;
}

bool ArmManipulator::RetreatClear(const RemovalInputs& in, const StandPose& stand, const Eigen::VectorXd& lifted) {
  // Out of the opening by backing the base up, the arm and the object held as they are: a retreat by the arm alone
  // would fold it into the torso. Checked every centimetre of the way.
  bool clear = true;
  for (double back = 0.01; clear && back < in.retreat + 0.01; back += 0.01) {
    SetStand(checker_.data(), stand.Moved(in.retreat_direction, std::min(back, in.retreat)));
    clear = checker_.Valid(lifted);
  }
  checker_.Expect({});
  return clear;
}

bool ArmManipulator::Paths(const RemovalInputs& in, const StandPose& stand, const Grasp& g,
                           const Eigen::VectorXd& at_pregrasp, const Eigen::VectorXd& lifted, RemovalPlan* plan) {
  const mjModel* m = checker_.model();
  mjData* d = checker_.data();
  // Tucked -> pregrasp, the object an obstacle.
  SetCheckScene({in.world, stand, g.opening, std::nullopt});  // the gripper as this grasp has it
  const PlanResult path = planner_->Plan(home_, at_pregrasp, in.seed);
  plan->time_guard_hits += path.time_guard_hit;
  plan->stand = stand;
  plan->grasp = g;
  if (!path.ok()) {
    plan->status = RemovalPlanStatus::kNoPath;
    plan->why = std::string("no path from the tucked arm to the grasp (") + PlanStatusName(path.status) + ")";
    return false;
  }
  // Back to the tucked arm once the object is put down: the base backed up, the object gone from the scene.
  SetCheckScene({in.world, stand.Moved(in.retreat_direction, in.retreat), g.opening, std::nullopt});
  const int object_qpos = m->jnt_qposadr[m->body_jntadr[in.body]];
  d->qpos[object_qpos + 2] -= 100.0;  // far below the floor: nothing moving reaches it
  const PlanResult home = planner_->Plan(lifted, home_, in.seed + 1);
  plan->time_guard_hits += home.time_guard_hit;
  if (!home.ok()) {
    plan->status = RemovalPlanStatus::kNoPath;
    plan->why = std::string("no path from the emptied hand back to the tucked arm (") + PlanStatusName(home.status) + ")";
    return false;
  }
  plan->status = RemovalPlanStatus::kPlanned;
  plan->why.clear();
  plan->to_home = home.waypoints;
  plan->to_pregrasp = path.waypoints;
  return true;
}

RemovalPlan ArmManipulator::PlanRemoval(const mjData* world, int body, const Box3& box, const ContainerFrame& frame,
                                        const std::array<double, 3>& interior, uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  RemovalPlan plan;
  plan.side = options_.side;
  plan.status = RemovalPlanStatus::kNoIk;
  plan.why = "no reachable, collision-free grasp";
  const std::vector<Grasp> grasps = GraspsInWorld(box, frame, interior);
  const Eigen::Vector3d out_of_opening = frame.DirectionToWorld(-Eigen::Vector3d::UnitY());
  plan.retreat_direction = Eigen::Vector2d(out_of_opening.x(), out_of_opening.y());
  RemovalInputs in;
  in.world = world;
  in.body = body;
  in.headroom = interior[2] - box.max[2];
  in.retreat = box.max[1] + 0.03;
  in.held_size = (Eigen::Vector3d(box.max[0], box.max[1], box.max[2]) -
                  Eigen::Vector3d(box.min[0], box.min[1], box.min[2])).norm();
  in.retreat_direction = plan.retreat_direction;
  in.seeds = IkSeeds(seed);
  // Grasps deep in a cupboard: the first solutions often rest the forearm on the floor board's edge, and raising
  // the elbow through the arm's redundancy lifts it clear.
  in.grasp_ik.raise_body = elbow_body_;
  in.grasp_ik.slide_iterations = elbow_body_ >= 0 ? 20 : 0;
  in.seed = seed;
  RemovalTally tally;
  for (const StandPose& stand : Stands(box, frame)) {
    if (!StandFits(in, stand)) continue;
    tally.Reached(1);
    for (const Grasp& g : grasps) {
      const std::optional<Eigen::VectorXd> at_grasp = GraspIk(in, g, &tally);
      if (!at_grasp) continue;
      tally.Reached(2);
      const std::optional<Eigen::VectorXd> at_pregrasp = PregraspIk(g, *at_grasp);
      if (!at_pregrasp) continue;
      tally.Reached(3);
      std::vector<Eigen::VectorXd> approach = Approach(in, g, *at_pregrasp);
      if (approach.empty()) continue;
      tally.Reached(4);
      std::vector<Eigen::VectorXd> lift = Lift(in, approach.back());
      if (lift.empty()) continue;
      tally.Reached(5);
      if (!RetreatClear(in, stand, lift.back())) continue;
      if (!Paths(in, stand, g, *at_pregrasp, lift.back(), &plan)) continue;
      plan.approach = std::move(approach);
      plan.lift = std::move(lift);
      plan.base_retreat = in.retreat;
      plan.planning_seconds = Seconds(start);
      return plan;
    }
  }
  if (plan.status == RemovalPlanStatus::kNoIk) plan.why = tally.Why();
  plan.planning_seconds = Seconds(start);
  return plan;
}

RemovalPlan PlanRemovalWithFirstArm(const std::vector<ArmManipulator*>& arms, const mjData* world, int body,
                                    const Box3& box, const ContainerFrame& frame, const std::array<double, 3>& interior,
                                    uint64_t seed, double* planning_seconds) {
  RemovalPlan chosen;
  chosen.why = "no arm to plan with";
  double seconds = 0.0;
  int guard_hits = 0;
  for (size_t a = 0; a < arms.size(); ++a) {
    RemovalPlan plan = arms[a]->PlanRemoval(world, body, box, frame, interior, seed);
    seconds += plan.planning_seconds;
    guard_hits += plan.time_guard_hits;
    if (plan.ok()) {
      chosen = std::move(plan);
      break;
    }
    const std::string why = arms.size() > 1 ? (plan.side == "l" ? "left arm: " : "right arm: ") + plan.why : plan.why;
    if (a == 0) {
      chosen = std::move(plan);
      chosen.why = why;
    } else {
      chosen.why += "; " + why;
    }
  }
  if (planning_seconds != nullptr) *planning_seconds = seconds;
  chosen.time_guard_hits = guard_hits;
  return chosen;
}

}  // namespace rummage
