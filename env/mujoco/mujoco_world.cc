#include "env/mujoco/mujoco_world.h"

#include <stdexcept>

#include "core/error.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/manipulation/arm_remover.h"
#include "env/mujoco/physics_health.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage {

MujocoWorld::MujocoWorld(const Domain& domain, const Catalog& catalog, const ObjectLibrary& objects,
                         const MujocoWorldOptions& options, Use use)
    : DomainWorld(domain), catalog_(catalog), objects_(objects), options_(options), use_(use), layout_(LayoutScene(domain, options.Layout())) {
  if (const std::optional<OptionProblem> problem = options_.Problem()) {
    throw InputError("mujoco world options", problem->key, problem->message);
  }
  InstallMujocoHandlers();
  const std::string robot = options_.robot_urdf.empty()    ? std::string()
                            : !options_.robot_mjcf.empty() ? options_.robot_mjcf
                                                           : UrdfToMjcf(options_.robot_urdf, options_.robot_extras);
  options_.robot_mjcf = robot;  // the parts below (the arm's IK model) see the robot the scene has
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
  MjModelPtr model = LoadMjcfString(DomainToMjcf(domain, objects, scene), "domain scene");
  if (use_ == Use::kSimulate) {
    const SceneSizes physics = PhysicsSizes(domain, scene);
    model->njmax = static_cast<int>(physics.njmax);
    model->nconmax = static_cast<int>(physics.nconmax);
    model->nstack = static_cast<int>(physics.nstack);
  }
  ForgetSeenAndRemoved();  // the parts read what is removed from the start
  physics_ = std::make_unique<ScenePhysics>(*this, layout_, std::move(model), use_ == Use::kSimulate);
  rig_ = std::make_unique<RobotRig>(*physics_, options_);
  perception_ = std::make_unique<ScenePerception>(*physics_, *rig_, options_, static_cast<int>(catalog.size()));
  // A view-only world only renders: it needs no remover. The arm's makes the robot's geoms collide.
  if (use_ == Use::kSimulate) {
    if (options_.removal == RemovalStrategy::kPr2Arm) {
      remover_ = std::make_unique<ArmRemover>(*physics_, *rig_, options_);
    } else {
      remover_ = std::make_unique<ScriptedRemover>(*physics_, *rig_, options_.cost_model, options_.settle_seconds);
    }
  }
  Reset(0);
}

MujocoWorld::~MujocoWorld() = default;

void MujocoWorld::Reset(uint64_t seed) {
  physics_->Reset();
  ForgetSeenAndRemoved();
  perception_->Reset(seed);
  if (remover_) remover_->Reset(seed);
}

std::optional<std::vector<int>> MujocoWorld::ViewWithout(int c, const std::vector<int>& removed) const {
  if (c < 0 || c >= num_containers()) throw std::out_of_range("ViewWithout: no container " + std::to_string(c));
  for (int o : removed) {
    if (o < 0 || o >= static_cast<int>(domain().objects.size())) {
      throw std::out_of_range("ViewWithout: no object " + std::to_string(o));
    }
  }
  std::vector<int> gone = removed;  // and what this world has taken out (on the side table)
  for (int o = 0; o < static_cast<int>(domain().objects.size()); ++o) {
    if (IsRemoved(o)) gone.push_back(o);
  }
  if (use_ == Use::kViewOnly) return perception_->ObjectsInViewWithout(c, gone);
  if (!domain_view_) domain_view_ = std::make_unique<MujocoWorld>(domain(), catalog_, objects_, options_, Use::kViewOnly);
  // The twin's objects where this world's stand now (removals may have pushed neighbours); the look poses its robot.
  const mjModel* m = model();
  mjData* twin = domain_view_->physics_->data();
  if (domain_view_->model()->nq != m->nq) throw std::logic_error("ViewWithout: the twin's joints differ");
  std::copy(data()->qpos, data()->qpos + m->nq, twin->qpos);
  mj_kinematics(domain_view_->model(), twin);
  return domain_view_->perception_->ObjectsInViewWithout(c, gone);
}

double MujocoWorld::ActionCost(const Action& action) const {
  if (!remover_) throw std::logic_error("a view-only MujocoWorld has no action costs");
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) return kUnaskable;
    return remover_->LookCost(action.container);
  }
  // An unseen object's plan would reveal where it is and whether it can be reached.
  if (!SearcherMayAskToRemove(action.object)) return kUnaskable;
  return remover_->Cost(action.object);
}

const RemovalPlan& MujocoWorld::ArmPlan(int o) const {
  const auto* arm = dynamic_cast<const ArmRemover*>(remover_.get());
  if (arm == nullptr) throw std::logic_error("ArmPlan: not a pr2-arm world");
  return arm->Plan(o);
}

Observation MujocoWorld::Look(int c, StepInfo* info) {
  Observation observation = perception_->Look(c, seen_, info);
  for (const ObjectSighting& sighting : observation.objects) seen_[static_cast<size_t>(sighting.object)] = true;
  return observation;
}

StepResult MujocoWorld::Step(const Action& action) {
  if (!remover_) throw std::logic_error("a view-only MujocoWorld cannot step");
  WarningCounter warnings(physics_->data());
  try {
    return StepUnguarded(action, warnings);
  } catch (const PhysicsError& e) {
    // MuJoCo gave up on this state (mju_error), or a removal found the simulation diverged (its warnings say so):
    // the step's physics are void, which ends the episode as unstable.
    StepResult result;
    result.info.physics_unstable = true;
    const bool diverged = warnings.Unstable();
    result.info.physics_warnings = warnings.Take();
    if (!diverged) ++result.info.physics_warnings["error"];
    result.info.sim_time = physics_->data()->time;
    return result;
  }
}

StepResult MujocoWorld::StepUnguarded(const Action& action, WarningCounter& warnings) {
  StepResult result;
  if (action.kind == Action::Kind::kLook) {
    if (action.container < 0 || action.container >= num_containers()) {
      return StepResult::Refused(Refusal::kNoSuchContainer, "look: no such container");
    }
    result.cost = remover_->LookCost(action.container);
    result.observation = Look(action.container, &result.info);
    remover_->Looked(action.container, &result.info);
  } else {
    const int o = action.object;
    std::string why;
    const Refusal refusal = domain_.RemovalRefusal(o, seen_, removed_, &why);
    if (refusal != Refusal::kNone) return StepResult::Refused(refusal, "remove: " + why);
    const int c = domain_.objects[static_cast<size_t>(o)].container;
    const Box3 was = CurrentBox(o);
    if (!remover_->Remove(o, &result)) return result;  // refused, the world as it was
    removed_[static_cast<size_t>(o)] = true;
    // Looked at again, so the rendering shows what the removal uncovered; the space the object took is free.
    result.observation = Look(c, &result.info);
    result.observation.free_space.push_back({c, was});
  }
  result.info.sim_time = physics_->data()->time;
  result.info.physics_unstable = warnings.Unstable();
  // Added to what the remover reported (its planner's time-guard warnings), not in place of it.
  for (const auto& [kind, n] : warnings.Take()) result.info.physics_warnings[kind] += n;
  return result;
}

}  // namespace rummage
