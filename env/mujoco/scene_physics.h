// The MuJoCo scene's model and state, as the world's parts share them (MujocoWorld, its robot rig, its perception
// and its removers): which body is which object, where an object stands now, and stepping the physics with the
// objects a removal cannot reach held still. It owns the mjModel and the mjData; what has been removed is the
// world's (DomainWorld), read through the world it is given.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/box.h"
#include "env/domain_world.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/world.h"

namespace rummage {

class ScenePhysics {
 public:
  // model: the domain's compiled scene (DomainToMjcf; its bodies object_<id>). simulate: false for a world that only
  // poses and renders (no mj_forward, no physics memory beyond the model's). world and layout must outlive this.
  ScenePhysics(const DomainWorld& world, const SceneLayout& layout, MjModelPtr model, bool simulate);

  mjModel* model() { return model_.get(); }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const Domain& domain() const { return world_.domain(); }
  const ContainerFrame& frame(int c) const { return layout_.frames[static_cast<size_t>(c)]; }
  double timestep() const { return model_->opt.timestep; }
  bool IsRemoved(int o) const { return world_.IsRemoved(o); }
  int NumRemoved() const { return world_.NumRemoved(); }

  int ObjectQpos(int o) const { return qpos_of_object_[static_cast<size_t>(o)]; }  // of its free joint
  int ObjectDof(int o) const { return dof_of_object_[static_cast<size_t>(o)]; }
  int ObjectOfGeom(int g) const { return object_of_geom_[static_cast<size_t>(g)]; }  // -1: not an object's
  int ObjectBody(int o) const { return body_of_object_[static_cast<size_t>(o)]; }
  // Object o's domain box moved with its body since the scene was built (its cupboard's frame).
  Box3 CurrentBox(int o) const;
  // Whether object o's centre is inside its own container's interior (by its current pose).
  bool InsideOwnContainer(int o) const;
  // Object o cannot stand between the camera and container c nor be reached from it: it was put down on the side
  // table, or it is of another container and still inside it.
  bool ApartFrom(int o, int c) const;

  // Back to the model's initial state (mj_resetData), everything derived brought up to date.
  void Reset();
  // After the state changed by hand: everything derived (mj_forward), or without physics what rendering needs.
  void UpdateDerived();
  // Sets a joint by name, and its position servo's target if it has one (so the servo holds it there); a name the
  // model lacks is left alone.
  void SetJoint(const char* name, double value);

  // One physics step: the driver first (a removal that moves the robot), then mj_step, then the held objects back
  // where they rest, then the frame listener.
  void Step();
  void Simulate(int steps);  // n steps
  int SettleSteps(double seconds) const { return static_cast<int>(seconds / timestep()); }
  void SetListener(FrameListener* listener) { listener_ = listener; }
  // Called before every physics step while set (empty: none).
  void SetDriver(std::function<void()> driver) { driver_ = std::move(driver); }

  // While object o is taken out of container c, the objects it cannot reach are held where they rest, their
  // contacts off: those still inside other containers (cupboards stand apart; a shelf's board is static) and those
  // put down before (slots are apart). Their resting contacts were most of every step's constraints. Objects of
  // c, o itself and objects pushed out of their cupboard (they may be falling) simulate. ReleaseHeld gives the
  // held objects back their state and contacts as they were.
  void HoldStillAllBut(int c, int o);
  void ReleaseHeld();
  // Geom g's collision bits from now on: what ReleaseHeld and RestoreConaffinity put back.
  void SetContactBits(int g, int contype, int conaffinity);
  void RestoreConaffinity(int g) { model_->geom_conaffinity[g] = conaffinity_[static_cast<size_t>(g)]; }

  // Every object's centre now (world frame), and how far the farthest-moved object since `start` went, leaving
  // out those removed and `moved` (the one being taken out): a removal's disturbance, scripted or by the arm.
  std::vector<Eigen::Vector3d> ObjectPositions() const;
  double LargestDisplacement(const std::vector<Eigen::Vector3d>& start, int moved) const;
  // Puts object o down at the side table's slot for the next removal, at rest, turned as quat says, its centre
  // above_floor above the table top (as high as it stood above its cupboard's floor).
  void PutOnSideTable(int o, double above_floor, const Eigen::Vector4d& quat);

 private:
  const DomainWorld& world_;
  const SceneLayout& layout_;
  bool simulate_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<int> object_of_geom_;  // geom id -> object id or -1
  std::vector<int> body_of_object_, qpos_of_object_, dof_of_object_;  // by object
  std::vector<int> contype_, conaffinity_;  // by geom: the resting collision bits
  struct Held {
    int object;
    std::array<double, 7> qpos;
    std::array<double, 6> qvel, qacc_warmstart;
  };
  std::vector<Held> held_;  // during a removal (HoldStillAllBut); Step puts them back after every step
  FrameListener* listener_ = nullptr;
  std::function<void()> driver_;
};

}  // namespace rummage
