// What an options struct's check reports: the first bad field, by the name its users spell, and what is wrong.
// Each struct's Problem() returns one; the code that knows where the options came from turns it into an
// InputError (ThrowIfProblem), so no check converts its own result by hand.
#pragma once

#include <optional>
#include <string>

#include "core/error.h"

namespace rummage {

struct OptionProblem {
  std::string key;
  std::string message;
};

// InputError(source, prefix + key, message) when there is a problem; nothing otherwise.
inline void ThrowIfProblem(const std::optional<OptionProblem>& problem, const std::string& source,
                           const std::string& prefix = "") {
  if (problem) throw InputError(source, prefix + problem->key, problem->message);
}

}  // namespace rummage
