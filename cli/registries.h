// The registries the commands share: built-in policies plus plugins, and the world kinds rummage offers.
#pragma once

#include <string>
#include <vector>

#include "env/world_registry.h"
#include "planners/policy_registry.h"

namespace rummage::cli {

PolicyRegistry MakeRegistry(const std::vector<std::string>& plugins);
WorldRegistry MakeWorldRegistry();

}  // namespace rummage::cli
