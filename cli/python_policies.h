// Python policies for the rummage program: --python-policy module:Class imports the class (a rummage.Policy
// subclass) into an embedded Python interpreter and registers it, as --plugin registers a C++ plugin's policies.
#pragma once

#include <string>
#include <vector>

#include "planners/policy_registry.h"

namespace rummage::cli {

// Throws InputError("--python-policy", spec, ...) for a spec that is not module:Class, a module that does not
// import, a class that is not there or not a rummage.Policy, a taken name; or when this rummage was built without
// Python (RUMMAGE_BUILD_PYTHON=OFF). The interpreter starts on the first call and lives until the program exits;
// the GIL is released when this returns, so trials on other threads can take it.
void LoadPythonPolicies(const std::vector<std::string>& specs, PolicyRegistry& registry);

}  // namespace rummage::cli
