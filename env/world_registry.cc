#include "env/world_registry.h"

#include "core/error.h"

namespace rummage {

nlohmann::json RenderingInfo::ToJson() const {
  return {{"egl_platform", platform}, {"egl_device", device}, {"egl_selection", selection},
          {"gl_vendor", vendor},      {"gl_renderer", renderer}, {"software", software}};
}

void WorldRegistry::Register(WorldInfo info, const std::string& origin) {
  if (info.name.empty() || !info.configure) throw InputError(origin, "world", "a world needs a name and a configure function");
  worlds_.Add(std::move(info), origin);
}

}  // namespace rummage
