#include "env/mujoco/mjcf_model.h"

#include <cstring>

#include "core/error.h"
#include "env/mujoco/physics_health.h"

namespace rummage {

MjModelPtr LoadMjcfString(const std::string& mjcf, const std::string& source) {
  InstallMujocoHandlers();  // MuJoCo's warnings never reach stdout or a log file in the working folder
  // mjVFS is about 2 MB: on the heap, never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw InputError(source, "mjcf", "cannot allocate the model text in MuJoCo's virtual file system");
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], mjcf.data(), mjcf.size());
  char error[1024] = {};
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw InputError(source, "mjcf", std::string("MuJoCo cannot compile it: ") + error);
  return MjModelPtr(model);
}

}  // namespace rummage
