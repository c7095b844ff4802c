// The scripted removal (removal "scripted"): the robot stands at the object's cupboard (so its head camera watches),
// and a scripted motion of the object's free joint lifts it up to 1 cm (within the headroom) and slides it straight
// out of the opening, upright, at kScriptedSlideSpeed, with the physics running, so anything it touches reacts; once
// clear of the cupboard it is put down on the side table (the carry through free air is not simulated) and the
// scene settles. Removals cost what the suite's cost model says; looks are free.
#pragma once

#include <Eigen/Core>
#include <array>

#include "env/cost_model.h"
#include "env/mujoco/container_frame.h"
#include "env/mujoco/remover.h"
#include "env/mujoco/robot_rig.h"
#include "env/mujoco/scene_physics.h"

namespace rummage {

// The scripted removal's speeds (metres per second): up by at most 1 cm, then straight out of the opening.
constexpr double kScriptedLiftSpeed = 0.1, kScriptedSlideSpeed = 0.5;

// The scripted removal's waypoints for an object whose centre stands at p0 (world frame) in the container whose
// frame is `frame`: p0, up by at most 1 cm (2 mm less than the headroom between its top and the board above), then
// straight out of the opening (the frame's -y) until its back face (depth deep) is 3 cm in front of it. The
// removal slides objects along it; a video replay animates it.
std::array<Eigen::Vector3d, 3> ScriptedRemovalPath(const Eigen::Vector3d& p0, double headroom, double depth,
                                                   const ContainerFrame& frame);

class ScriptedRemover final : public Remover {
 public:
  ScriptedRemover(ScenePhysics& physics, RobotRig& rig, CostModel cost_model, double settle_seconds)
      : physics_(physics), rig_(rig), cost_model_(cost_model), settle_seconds_(settle_seconds) {}

  void Reset(uint64_t) override {}
  double LookCost(int) const override { return 0.0; }
  void Looked(int, StepInfo*) override {}
  double Cost(int o) const override;
  bool Remove(int o, StepResult* result) override;  // never refuses

 private:
  // Slides object o out of its cupboard's opening, then puts it down on the side table; returns how far any other
  // object moved meanwhile (metres).
  double CarryOut(int o);

  ScenePhysics& physics_;
  RobotRig& rig_;
  CostModel cost_model_;
  double settle_seconds_;
};

}  // namespace rummage
