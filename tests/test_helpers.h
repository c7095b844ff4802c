// Small helpers shared by the test suites.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <string>

#include "core/random.h"
#include "env/mujoco/object_library.h"
#include "env/world.h"
#include "inference/catalog.h"
#include "inference/composition_prior.h"

namespace rummage {
struct MujocoWorldOptions;  // env/mujoco/mujoco_world.h
}  // namespace rummage

namespace rummage::testing {

// A random well-conditioned prior over `types` types: mu in [-1, 1], Sigma = A A^T / d + 0.3 I.
CompositionPrior RandomPrior(int types, Rng& rng);

// Runs fn, expects an InputError whose message contains every fragment (e.g. the file and the field).
void ExpectInputError(const std::function<void()>& fn, const std::vector<std::string>& fragments);

// Writes text to a fresh file under the test's temporary directory and returns its path.
std::string WriteTempFile(const std::string& name, const std::string& text);

// Result of running the rummage binary.
struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};
CommandResult RunRummage(const std::string& arguments);
// Expects exit code 2 and one line "rummage: error: ..." holding every fragment.
void ExpectCleanError(const CommandResult& result, const std::vector<std::string>& fragments);

std::string SourcePath(const std::string& relative);

// The shipped kitchen catalog, the prior fitted to the shipped example containers, and a type index by name.
const Catalog& KitchenCatalog();
const CompositionPrior& KitchenPrior();
int KitchenType(const char* name);
// The ids of the objects an observation reports, sorted.
std::vector<int> SeenIds(const Observation& observation);

// The shipped catalog's MJCF object assets.
const ObjectLibrary& KitchenObjects();
// A MuJoCo world with the PR2 (the repository's URDF and MJCF extras), everything else at its defaults.
MujocoWorldOptions Pr2WorldOptions();

}  // namespace rummage::testing
