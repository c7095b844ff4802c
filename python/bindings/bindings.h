// The pieces of the _rummage extension, one file each: registries and suites, the search context and belief,
// the environment, Python policies, the suite runner. The binding is thin: every rule lives in the C++ libraries.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "benchmark/runner/trial_env.h"

#include "env/world_registry.h"
#include "planners/policy_registry.h"

namespace rummage::python {

// The registries this Python process uses: built-in policies, plugins loaded with load_plugin(), policies
// registered from Python; the shelf and MuJoCo worlds. Suites are loaded against them.
PolicyRegistry& Policies();
const WorldRegistry& Worlds();

// An observation as a dict of numpy arrays; batched: several, stacked on a first axis (VectorEnv).
pybind11::dict ObservationArrays(const TrialEnv& env, const std::vector<const EnvObservation*>& obs, bool batched);
pybind11::array_t<bool> MaskArray(const std::vector<uint8_t>& mask);
// A step's info: the action mask, the trial, the episode's status and counts, a refusal, the world's step info.
pybind11::dict InfoDict(TrialEnv& env, const EnvStepResult* step);

void BindRegistries(pybind11::module_& m);
void BindVectorEnv(pybind11::module_& m);
void BindContext(pybind11::module_& m);
void BindEnv(pybind11::module_& m);
void BindPolicies(pybind11::module_& m);
void BindBench(pybind11::module_& m);

}  // namespace rummage::python
