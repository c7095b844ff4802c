#include "env/world_registry.h"

#include "core/error.h"

namespace rummage {

void WorldRegistry::Register(WorldInfo info, const std::string& origin) {
  if (info.name.empty() || !info.configure) throw InputError(origin, "world", "a world needs a name and a configure function");
  if (Find(info.name) != nullptr) throw InputError(origin, info.name, "duplicate world name (already registered)");
  worlds_.push_back(std::move(info));
}

const WorldInfo* WorldRegistry::Find(const std::string& name) const {
  for (const WorldInfo& info : worlds_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

const WorldInfo& WorldRegistry::Require(const std::string& name, const std::string& source,
                                        const std::string& field) const {
  if (const WorldInfo* info = Find(name)) return *info;
  std::string known;
  for (const WorldInfo& info : worlds_) known += (known.empty() ? "" : ", ") + info.name;
  throw InputError(source, field, "unknown world '" + name + "' (known: " + known + ")");
}

}  // namespace rummage
