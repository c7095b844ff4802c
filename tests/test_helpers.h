// Small helpers shared by the test suites.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <set>
#include <string>

#include "core/enum_names.h"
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

// Every value from the first to `last` of an enum has its own name in `names`, and each name parses back to its
// value (core/enum_names.h); a name not in the table is refused and leaves the value alone.
template <typename Enum, std::size_t N>
void ExpectNamesEveryValue(const EnumName<Enum> (&names)[N], Enum last) {
  ASSERT_EQ(static_cast<std::size_t>(last) + 1, N) << "the table and the enum differ in length";
  std::set<std::string> seen;
  for (std::size_t i = 0; i < N; ++i) {
    const Enum value = static_cast<Enum>(i);
    const std::string name = NameIn(names, value);
    EXPECT_NE(name, "unknown") << "value " << i << " has no name";
    EXPECT_TRUE(seen.insert(name).second) << name << " twice";
    Enum parsed = last;
    ASSERT_TRUE(ParseIn(names, name, &parsed)) << name;
    EXPECT_EQ(parsed, value) << name;
  }
  Enum untouched = last;
  EXPECT_FALSE(ParseIn(names, "no-such-name", &untouched));
  EXPECT_EQ(untouched, last);
}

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
// The whole of a file; "" if it cannot be read. ReadSourceFile: a file of the source tree, relative to its root.
std::string ReadFile(const std::string& path);
std::string ReadSourceFile(const std::string& relative);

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
