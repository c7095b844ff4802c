#include "env/mujoco/scripted_remover.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

namespace rummage {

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

double ScriptedRemover::Cost(int o) const {
  return RemovalCost(cost_model_, physics_.domain().objects[static_cast<size_t>(o)].box);
}

bool ScriptedRemover::Remove(int o, StepResult* result) {
  rig_.PoseToLookAt(physics_.domain().objects[static_cast<size_t>(o)].container);
  result->info.disturbance_m = CarryOut(o);
  result->cost = Cost(o);
  return true;
}

double ScriptedRemover::CarryOut(int o) {
  const Domain& domain = physics_.domain();
  const DomainObject& object = domain.objects[static_cast<size_t>(o)];
  physics_.HoldStillAllBut(object.container, o);
  struct Release {
    ScenePhysics& physics;
    ~Release() { physics.ReleaseHeld(); }  // also when the physics fails mid-removal
  } release{physics_};
  mjData* data = physics_.data();
  const int q = physics_.ObjectQpos(o), dof = physics_.ObjectDof(o);
  const std::vector<Eigen::Vector3d> start = physics_.ObjectPositions();
  // Waypoints of the object's centre: up by at most 1 cm (less if the top board is nearer), then straight out of
  // the opening until its back face is 3 cm in front of it. Joint velocities follow the path, so contacts see a
  // moving body; the orientation is held as it stood.
  const ContainerFrame& frame = physics_.frame(object.container);
  const Eigen::Vector3d origin = frame.origin;
  const Eigen::Vector3d p0(data->qpos + q);
  const Eigen::Vector4d quat(data->qpos + q + 3);
  const double top = p0.z() + 0.5 * (object.box.max[2] - object.box.min[2]);  // at most the scaled body's top
  const double headroom = origin.z() + domain.containers[static_cast<size_t>(object.container)].interior[2] - top;
  const auto [start_point, p1, p2] = ScriptedRemovalPath(p0, headroom, object.box.max[1] - object.box.min[1], frame);
  const double dt = physics_.timestep();
  const auto hold = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& velocity) {
    for (int a = 0; a < 3; ++a) {
      data->qpos[q + a] = p[a];
      data->qpos[q + 3 + a] = quat[a];
      data->qvel[dof + a] = velocity[a];
      data->qvel[dof + 3 + a] = 0.0;
    }
    data->qpos[q + 6] = quat[3];
  };
  for (const auto& [from, to, speed] : {std::tuple{p0, p1, kScriptedLiftSpeed}, std::tuple{p1, p2, kScriptedSlideSpeed}}) {
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / speed / dt)));
    const Eigen::Vector3d velocity = (to - from) / (steps * dt);
    for (int k = 1; k <= steps; ++k) {
      hold(from + (to - from) * (static_cast<double>(k) / steps), velocity);
      physics_.Step();
    }
  }
  physics_.PutOnSideTable(o, p0.z() - origin.z(), quat);
  physics_.Simulate(physics_.SettleSteps(settle_seconds_));
  return physics_.LargestDisplacement(start, o);
}

}  // namespace rummage
