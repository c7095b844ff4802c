// Suites as the Python side holds them: loaded against the process's registries and shared by whoever uses them
// (an environment keeps its suite alive).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "benchmark/runner/suite.h"

namespace rummage::python {

// id_or_path: a task id, a shipped suite's name or a suite file. policies (optional): a "policies" array that
// replaces the suite's (validated as the file's would be).
std::shared_ptr<const Suite> LoadSharedSuite(const std::string& id_or_path,
                                             const std::optional<nlohmann::json>& policies = std::nullopt);

}  // namespace rummage::python
