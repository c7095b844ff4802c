// Loading MJCF text from memory through MuJoCo's virtual file system (MuJoCo 2.2 has no model-editing API, so
// scenes are composed as MJCF text).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace rummage {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text; throws InputError(source, "mjcf", <MuJoCo's message>) if it does not compile.
MjModelPtr LoadMjcfString(const std::string& mjcf, const std::string& source);

}  // namespace rummage
