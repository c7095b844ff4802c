// Versioned task ids, as the benchmarks users know name their tasks (Gymnasium's "CartPole-v1", ManiSkill's
// "PickCube-v1"): "rummage/paper-fig4-v1" is the shipped suite whose file says so in its "id" field. A change to
// what a suite measures bumps the version; an older version is refused naming the current one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rummage {

struct TaskId {
  std::string name;  // "rummage/paper-fig4": a namespace, '/', a name of [a-z0-9-]
  int version = 0;   // >= 1
  std::string ToString() const { return name + "-v" + std::to_string(version); }
};

// "rummage/paper-fig4-v1" -> {"rummage/paper-fig4", 1}; nullopt for anything else (length bounded, no regex).
std::optional<TaskId> ParseTaskId(const std::string& text);

// The known ids closest to text by edit distance (at most three, nearest first, only those within half the longer
// length), for "unknown task" errors.
std::vector<std::string> ClosestIds(const std::string& text, const std::vector<std::string>& known);

}  // namespace rummage
