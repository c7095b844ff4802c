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
// The world is put together from parts, each in its own file: ScenePhysics (model, state, stepping, holding objects
// still), RobotRig (posing the robot, the head solve, travel times), ScenePerception (rendering, detection with the
// noisy detector, point clouds) and a Remover (ScriptedRemover, or ArmRemover in manipulation/). The world keeps
// construction, Reset, the dispatch of Step, and the seen and removed bookkeeping.
//
// With removal kPr2Arm (env/mujoco/manipulation/arm_remover.h) the PR2's arm does the removals instead of the script: the
// robot's geoms collide, each removal is planned (ArmManipulator: stand, grasp, IK, approach, lift, retreat, OMPL
// paths) and carried out with the physics running, and every action costs the seconds the robot moves. Step's
// info then also has motion_s and arm_planning_s, and the arm's failures are the refusals kNoIk, kNoPath, kDropped
// and kArmCollision.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "env/domain.h"
#include "env/domain_world.h"
#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/remover.h"
#include "env/mujoco/robot_rig.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/scene_perception.h"
#include "env/mujoco/scene_physics.h"
#include "env/mujoco/scripted_remover.h"
#include "env/world.h"
#include "inference/catalog.h"

namespace rummage {

class WarningCounter;  // env/mujoco/physics_health.h

class MujocoWorld final : public DomainWorld {
 public:
  // kViewOnly: a world that only poses the robot and renders (ObjectsInView, e.g. the suites' hidden-target check),
  // built without the physics memory (its mjData is CompileSizes') and without a remover; Step and ActionCost
  // throw std::logic_error. What it sees is what a kSimulate world sees (tests/env/mujoco/mujoco_world_test.cc).
  enum class Use { kSimulate, kViewOnly };
  // An EglContext must be current on the calling thread. Throws InputError on invalid options or MJCF. The domain
  // and the library must outlive the world.
  MujocoWorld(const Domain& domain, const Catalog& catalog, const ObjectLibrary& objects,
              const MujocoWorldOptions& options, Use use = Use::kSimulate);
  ~MujocoWorld() override;

  // Rebuilds the whole state (poses, velocities, what has been seen, the detector's generator) deterministically
  // from the seed.
  void Reset(uint64_t seed) override;

  StepResult Step(const Action& action) override;
  // The remover's: kScripted, removals as the cost model says, looks free. kPr2Arm: the seconds the robot will move
  // (ArmRemover::LookCost, ArmRemover::Cost); an object the arm cannot take out costs +infinity.
  double ActionCost(const Action& action) const override;
  // Renders container c as Look does and returns the objects in view (true ids, no detector noise), changing
  // nothing but the robot's pose and the last frame.
  std::vector<int> ObjectsInView(int c) override { return perception_->ObjectsInView(c); }
  // Rendered in a view-only twin of this world built from the same domain and options (made on first use), its
  // objects put where this world's stand now, so the live scene, its robot and its last frame are untouched; a
  // view-only world answers from its own scene.
  std::optional<std::vector<int>> ViewWithout(int c, const std::vector<int>& removed) const override;
  void SetFrameListener(FrameListener* listener) override { physics_->SetListener(listener); }

  // Where container c's interior frame (observations' coordinates) sits in the world, and its corner.
  const ContainerFrame& container_frame(int c) const { return physics_->frame(c); }
  const Eigen::Vector3d& ContainerOrigin(int c) const { return container_frame(c).origin; }
  const mjModel* model() const { return physics_->model(); }
  const mjData* data() const { return physics_->data(); }
  // What the last look perceived (depth, segmentation; no colour), and a picture of it: the same camera and pose,
  // colour with every effect on, the whole scene.
  const Frame& last_frame() const { return perception_->last_frame(); }
  Frame RenderPicture() { return perception_->RenderPicture(); }
  // The geoms a look into container c leaves out of its perception pass: objects put down on the side table, and
  // objects of other cupboards still inside their own cupboard (by their current pose). None of them can stand
  // between the camera and c's interior; an object pushed out of its cupboard stays in every look.
  // tests/env/mujoco/mujoco_world_test.cc (OnePassPerceptionSeesWhatTheTwoPassPerceptionSaw) checks that the detections and
  // the octree are unchanged.
  std::vector<uint8_t> GeomsHiddenFromLook(int c) const { return perception_->GeomsHiddenFromLook(c); }
  // The camera that shows container c: the robot's head camera (where the world last posed the robot), or the
  // fixed camera of c without a robot.
  int ViewCamera(int container) const { return rig_->ViewCamera(container); }
  // The robot's head camera, -1 without a robot.
  int HeadCamera() const { return rig_->HeadCamera(); }
  // The body of object o (a domain object id).
  int ObjectBody(int o) const { return physics_->ObjectBody(o); }
  // While a removal's physics runs (inside Step): the tool body of the hand that moves, -1 when none does (a
  // scripted slide, or between steps).
  int MovingHandBody() const { return remover_ ? remover_->MovingHandBody() : -1; }
  // For tests that break the physics on purpose (e.g. a NaN velocity), or move fixed bodies into an arm's way.
  mjData* mutable_data() { return physics_->data(); }
  mjModel* mutable_model() { return physics_->model(); }
  // pr2-arm worlds: the plan Step would carry out to remove object o (a seen, not removed object), made now if the
  // scene changed since it was last asked for (as ActionCost does). Throws std::logic_error in another world.
  const RemovalPlan& ArmPlan(int o) const;
  // Advances the physics by n steps, handing each to the frame listener.
  void Simulate(int steps) { physics_->Simulate(steps); }
  // Object o's domain box moved with its body since the scene was built (its cupboard's frame).
  Box3 CurrentBox(int o) const { return physics_->CurrentBox(o); }

 private:
  StepResult StepUnguarded(const Action& action, WarningCounter& warnings);
  // A look into c: the perception's new detections become seen.
  Observation Look(int c, StepInfo* info);

  const Catalog& catalog_;
  const ObjectLibrary& objects_;
  MujocoWorldOptions options_;
  Use use_;
  SceneLayout layout_;
  // The parts, in the order they are built (each refers to those before it).
  std::unique_ptr<ScenePhysics> physics_;
  std::unique_ptr<RobotRig> rig_;
  std::unique_ptr<ScenePerception> perception_;
  std::unique_ptr<Remover> remover_;  // none in a view-only world
  mutable std::unique_ptr<MujocoWorld> domain_view_;  // ViewWithout's twin (kViewOnly), of a kSimulate world
};

}  // namespace rummage
