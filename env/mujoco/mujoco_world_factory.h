// The "mujoco" world kind: a suite's "mujoco" block read into MujocoWorldOptions, and the factory that builds worlds
// with it, converting the robot once per suite and hashing the files the results depend on.
#pragma once

#include "env/world_registry.h"

namespace rummage {

// "mujoco": suites give a "mujoco" block (docs/formats.md); "cost_model" is honoured. Loads the catalog's object
// library once; worlds render through a headless EGL context made per thread on first use.
void RegisterMujocoWorld(WorldRegistry& registry);

}  // namespace rummage
