// The MuJoCo world: a domain instantiated as a MuJoCo scene (env/mujoco/scene_mjcf.h), perceived through rendered
// cameras, so occlusion, viewpoint and clutter come from real rendering. Implements the same World interface as
// the shelf simulator, so every policy runs unchanged.
//
// Look(c): with a robot, drives its base in front of cupboard c and turns its head (pan/tilt, solved so the
// camera's optical axis meets the cupboard's interior centre), then renders its head camera; without one, renders
// cupboard c's fixed camera. An object is detected when at least `min_pixels` of its pixels (over all its geoms) are
// visible; segmentation gives its type (perfect recognition, as in the paper, unless the noisy detector is on: each
// look then misses a visible object with probability miss_rate, and an object's first detection reports a wrong
// type, drawn uniformly, with probability confusion_rate, a mistake it keeps). The depth image becomes a point
// cloud in the container frame with the camera as ray origin.
//
// Remove(o): the object must have been detected and have nothing in front of it (as in the shelf world). A scripted
// motion of its free joint then lifts it up to 1 cm (within the headroom) and slides it straight out of the opening,
// upright, at 0.5 m/s, with the physics running, so anything it touches reacts; once clear of the cupboard it is
// put down on the side table (the carry through free air is not simulated), the scene settles, and the cupboard is
// looked at again, so the rendering shows what the removal uncovered. With a robot, it first stands and looks at
// the cupboard it takes from. The space the object took is reported free.
// Every physics step is handed to the frame listener, if any.
//
// Sightings report an object's box where the object stands when it is first detected (its domain box moved with its
// body), e.g. after an earlier removal pushed it; an object already seen is not reported again. Step's info: visible_objects (in view of the look, detected
// or not), missed_detections (visible, not yet seen, missed by the noisy detector this time), sim_time (s), for a
// removal disturbance_m (the largest displacement of any object left in the cupboards), and MuJoCo's warnings of the
// step per kind; a bad qpos/qvel/qacc marks the step physics_unstable. A missed object still blocks removals behind
// it (the truth decides what can be pulled out; Step refuses with Refusal::kBlocked); looking again may detect it.
// Removal costs follow the suite's cost model, as in the shelf world; looks are free.
//
// With removal kPr2Arm (env/mujoco/arm_removal.cc) the PR2's arm does the removals instead of the script: the
// robot's geoms collide, each removal is planned (ArmManipulator: stand, grasp, IK, approach, lift, retreat, OMPL
// paths) and carried out with the physics running, and every action costs the seconds the robot moves. Step's
// info then also has motion_s and arm_planning_s, and the arm's failures are the refusals kNoIk, kNoPath, kDropped
// and kArmCollision.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "env/domain.h"
#include "env/domain_world.h"
#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/world.h"
#include "core/random.h"
#include "env/cost_model.h"
#include "inference/catalog.h"

namespace rummage {

class WarningCounter;  // env/mujoco/physics_health.h

// The scripted removal's speeds (metres per second): up by at most 1 cm, then straight out of the opening.
constexpr double kScriptedLiftSpeed = 0.1, kScriptedSlideSpeed = 0.5;

// The scripted removal's waypoints for an object whose centre stands at p0 (world frame) in the container whose
// frame is `frame`: p0, up by at most 1 cm (2 mm less than the headroom between its top and the board above), then
// straight out of the opening (the frame's -y) until its back face (depth deep) is 3 cm in front of it. The world
// slides objects along it; a video replay animates it.
std::array<Eigen::Vector3d, 3> ScriptedRemovalPath(const Eigen::Vector3d& p0, double headroom, double depth,
                                                   const ContainerFrame& frame);

class MujocoWorld final : public DomainWorld {
 public:
  // kViewOnly: a world that only poses the robot and renders (ObjectsInView, e.g. the suites' hidden-target check),
  // built without the physics memory (its mjData is CompileSizes'); Step throws std::logic_error. What it sees is
  // what a kSimulate world sees (tests/env/mujoco/mujoco_world_test.cc).
  enum class Use { kSimulate, kViewOnly };
  // An EglContext must be current on the calling thread. Throws InputError on invalid options or MJCF. The domain
  // and the library must outlive the world.
  MujocoWorld(const Domain& domain, const Catalog& catalog, const ObjectLibrary& objects,
              const MujocoWorldOptions& options, Use use = Use::kSimulate);

  // Rebuilds the whole state (poses, velocities, what has been seen, the detector's generator) deterministically
  // from the seed.
  void Reset(uint64_t seed) override;

  StepResult Step(const Action& action) override;
  // kScripted: removals as the cost model says, looks free. kPr2Arm: the seconds the robot will move: for a look
  // the base's drive, the torso and the head (URDF speeds); for a removal the drive to where it stands, the planned
  // arm motions, the retreat, the carry to the side table and back, and the drive to look again. A removal's plan is
  // made here if needed and kept for Step until a removal changes the scene; an object the arm cannot take out
  // costs +infinity.
  double ActionCost(const Action& action) const override;
  // Renders container c as Look does and returns the objects in view (true ids, no detector noise), changing
  // nothing but the robot's pose and the last frame.
  std::vector<int> ObjectsInView(int c) override;
  void SetFrameListener(FrameListener* listener) override { listener_ = listener; }

  // Where container c's interior frame (observations' coordinates) sits in the world, and its corner.
  const ContainerFrame& container_frame(int c) const { return layout_.frames[static_cast<size_t>(c)]; }
  const Eigen::Vector3d& ContainerOrigin(int c) const { return container_frame(c).origin; }
  const mjModel* model() const { return model_.get(); }
  const Frame& last_frame() const { return frame_; }  // what the last look perceived (depth, segmentation; no colour)
  // A picture of what the last look saw: the same camera and pose, colour with every effect on, the whole scene.
  Frame RenderPicture();
  // The geoms a look into container c leaves out of its perception pass: objects put down on the side table, and
  // objects of other cupboards still inside their own cupboard (by their current pose). None of them can stand
  // between the camera and c's interior; an object pushed out of its cupboard stays in every look.
  // tests/env/mujoco/mujoco_world_test.cc (OnePassPerceptionSeesWhatTheTwoPassPerceptionSaw) checks that the detections and
  // the octree are unchanged.
  std::vector<uint8_t> GeomsHiddenFromLook(int c) const;
  const mjData* data() const { return data_.get(); }
  // The camera that shows container c: the robot's head camera (where the world last posed the robot), or the
  // fixed camera of c without a robot.
  int ViewCamera(int container) const { return robot_camera_ >= 0 ? robot_camera_ : container; }
  // For tests that break the physics on purpose (e.g. a NaN velocity), or move fixed bodies into an arm's way.
  mjData* mutable_data() { return data_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  // pr2-arm worlds: the plan Step would carry out to remove object o (a seen, not removed object), made now if the
  // scene changed since it was last asked for (as ActionCost does).
  const RemovalPlan& ArmPlan(int o) const { return PlanFor(o); }
  // Advances the physics by n steps, handing each to the frame listener.
  void Simulate(int steps);
  // Object o's domain box moved with its body since the scene was built (its cupboard's frame).
  Box3 CurrentBox(int o) const;

 private:
  Observation Look(int container, StepInfo* info);
  StepResult StepUnguarded(const Action& action, WarningCounter& warnings);
  void StepPhysics();
  // Whether object o's centre is inside its own container's interior (by its current pose).
  bool InsideOwnContainer(int o) const;
  // Object o cannot stand between the camera and container c nor be reached from it: it was put down on the side
  // table, or it is of another container and still inside it. (GeomsHiddenFromLook, HoldStillAllBut.)
  bool ApartFrom(int o, int c) const;
  // While object o is taken out of container c, the objects it cannot reach are held where they rest, their
  // contacts off: those still inside other containers (cupboards stand apart; a shelf's board is static) and those
  // put down before (slots are apart). Their resting contacts were most of every step's constraints. Objects of
  // c, o itself and objects pushed out of their cupboard (they may be falling) simulate. ReleaseHeld gives the
  // held objects back their state and contacts as they were.
  void HoldStillAllBut(int c, int o);
  void ReleaseHeld();
  // Every object's centre now (world frame), and how far the farthest-moved object since `start` went, leaving
  // out those removed and `moved` (the one being taken out): a removal's disturbance, scripted or by the arm.
  std::vector<Eigen::Vector3d> ObjectPositions() const;
  double LargestDisplacement(const std::vector<Eigen::Vector3d>& start, int moved) const;
  // Slides object o out of its cupboard's opening, then puts it down on the side table; returns how far any other
  // object moved meanwhile (metres).
  double CarryOut(int o);
  // Puts object o down at the next side-table slot, at rest, turned as quat says, its centre above_floor above the
  // table top (as high as it stood above its cupboard's floor).
  void PutOnSideTable(int o, double above_floor, const Eigen::Vector4d& quat);
  int ReportedType(int object);
  int PoseRobotToLookAt(int container);  // returns the camera id to render
  // After the state changed by hand: everything derived (mj_forward), or in a view-only world what rendering needs.
  void UpdateDerived();
  void SetJoint(const char* name, double value);

  // pr2-arm removals (env/mujoco/arm_removal.cc). Where the robot's base, torso and head stand: the durations of
  // its moves are worked out from these.
  struct RobotPlacement {
    double x = 0.0, y = 0.0, yaw = 0.0, torso = 0.0, head_pan = 0.0, head_tilt = 0.0;
  };
  void SetUpArm();                           // from the constructor: bindings, collision bits, look placements
  RobotPlacement PlacementNow() const;       // as data_ has the robot
  double TravelSeconds(const RobotPlacement& from, const RobotPlacement& to) const;
  // Object o's removal plan for the scene as it is (made on first use, kept until a removal changes the scene).
  const RemovalPlan& PlanFor(int o) const;
  // What carrying out `plan` takes, in seconds, from where the robot stands now to looking into o's cupboard again:
  // the planned (simulated) motions plus ArmDrivingSeconds, the moves that are charged but not simulated.
  double ArmRemovalSeconds(int o, const RemovalPlan& plan) const;
  double ArmDrivingSeconds(int o, const RemovalPlan& plan) const;
  // Step's pr2-arm removal of o (a removal Domain::RemovalRefusal allows): plans (or takes the cached plan),
  // carries it out and fills in the cost and info; false with *result the refusal when the arm cannot.
  bool ArmRemovalStep(int o, StepResult* result);
  // Carries out object o's plan. On a failure (kDropped, kArmCollision) the world is put back as it was and *why
  // says what happened.
  Refusal ArmRemove(int o, const RemovalPlan& plan, std::string* why, double* disturbance);
  // Runs the arm along t (the robot driven, the physics stepping); false and *why when it hits something fixed.
  bool RunArm(const Trajectory& t, std::string* why);
  bool ArmHitsFixed(std::string* why) const;
  void DriveRobot();  // before every physics step of an arm removal: the robot's joints where the motion has them
  // The object moving with the tool from now on (-1: none), its contacts with the robot off.
  void Carry(int o);

  MujocoWorldOptions options_;
  Use use_;
  SceneLayout layout_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::unique_ptr<OffscreenRenderer> renderer_;           // perception (OffscreenRenderer::Buffers::kPerception)
  std::unique_ptr<OffscreenRenderer> picture_renderer_;  // as the model says (multisampled), made on first use
  Frame frame_;
  std::vector<int> object_of_geom_;  // geom id -> object id or -1
  std::vector<int> qpos_of_object_;  // object id -> qpos address of its free joint
  std::vector<int> dof_of_object_;   // object id -> qvel address of its free joint
  std::vector<int> reported_type_;   // object id -> the type its first detection reported, -1 before that
  std::vector<int> geom_contype_, geom_conaffinity_;  // as compiled, for ReleaseHeld
  struct Held {
    int object;
    std::array<double, 7> qpos;
    std::array<double, 6> qvel, qacc_warmstart;
  };
  std::vector<Held> held_;  // during a removal (HoldStillAllBut); StepPhysics puts them back after every step
  int num_types_ = 0;
  Rng rng_;
  int robot_camera_ = -1;
  int camera_ = -1;  // of the last render
  int removed_count_ = 0;
  FrameListener* listener_ = nullptr;
  uint64_t seed_ = 0;

  // pr2-arm state.
  // Each arm (ArmSides() order) with the robot joint index of each of its joints and fingers (robot_qpos_ order).
  struct ArmDrive {
    std::unique_ptr<ArmManipulator> arm;
    std::vector<size_t> joints, fingers;
  };
  std::vector<ArmDrive> arms_;
  const ArmDrive& ArmFor(const RemovalPlan& plan) const;  // the arm that made the plan
  const ArmDrive* active_arm_ = nullptr;                   // the one moving, during an arm removal
  struct CachedPlan {
    int scene = -1;  // removed_count_ when it was made
    RemovalPlan plan;
    // Once carrying the plan out failed: how (kDropped, kArmCollision). The same scene gives the same plan and the
    // same failure, so asking again is refused at once.
    Refusal executed = Refusal::kNone;
    std::string executed_why;
    Eigen::Vector3d object_at = Eigen::Vector3d::Zero();  // where the object stood (world frame)
  };
  mutable std::map<int, CachedPlan> plans_;  // by object
  const CachedPlan& CachedPlanFor(int o) const;  // planned for the scene as it stands, at most once per scene
  mutable double arm_planning_pending_ = 0.0;  // planning seconds not yet reported by a step
  std::vector<RobotPlacement> look_placements_;  // by container
  RobotPlacement robot_at_;                      // where the last action left the robot
  double torso_speed_ = 1.0, head_pan_speed_ = 1.0, head_tilt_speed_ = 1.0;  // the URDF's velocity limits
  std::vector<int> robot_qpos_, robot_dof_;  // every robot joint (all joints but the objects' free ones)
  std::vector<int> robot_actuator_;          // by robot joint: its position servo, or -1
  size_t base_x_drive_index_ = 0, base_y_drive_index_ = 0;
  std::vector<uint8_t> robot_geom_;          // by geom
  bool driving_ = false;
  std::vector<double> drive_qpos_, drive_qvel_;  // by robot joint, while driving_
  int carried_ = -1;
  Eigen::Vector3d carried_pos_ = Eigen::Vector3d::Zero();  // in the tool frame
  Eigen::Vector4d carried_quat_ = Eigen::Vector4d(1, 0, 0, 0);
  MjDataPtr undo_;  // the state before an arm removal, put back if it fails
};

}  // namespace rummage
