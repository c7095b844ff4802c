#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include "core/error.h"
#include "planners/plugin.h"

namespace rummage {

void LoadPolicyPlugin(const std::string& path, PolicyRegistry& registry) {
  // RTLD_LOCAL: two plugins may use the same internal symbol names. The handle is kept for the process lifetime
  // because the registered factories live in the library.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw InputError(path, "", std::string("cannot load plugin: ") + (why ? why : "unknown dlopen error"));
  }
  using EntryPoint = const PluginInfo* (*)();
  void* symbol = ::dlsym(handle, RUMMAGE_PLUGIN_ENTRY_POINT);
  if (symbol == nullptr) {
    ::dlclose(handle);
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, "not a Rummage plugin: entry point not found");
  }
  // Calling a data symbol of that name would jump into data: check that it is a function first.
  Dl_info where{};
  void* entry_info = nullptr;
  const bool described = ::dladdr1(symbol, &where, &entry_info, RTLD_DL_SYMENT) != 0 && entry_info != nullptr;
  const auto* entry = static_cast<const ElfW(Sym)*>(entry_info);
  if (!described || ELF64_ST_TYPE(entry->st_info) != STT_FUNC) {
    ::dlclose(handle);
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, "not a Rummage plugin: the entry point is not a function");
  }
  const PluginInfo* info = nullptr;
  try {
    info = reinterpret_cast<EntryPoint>(symbol)();
  } catch (...) {
    ::dlclose(handle);
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, "the plugin's entry point threw");
  }
  if (info == nullptr || info->register_policies == nullptr) {
    ::dlclose(handle);
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, "plugin returned no registration function");
  }
  if (info->abi_version != RUMMAGE_PLUGIN_ABI_VERSION) {
    const int abi = info->abi_version;
    ::dlclose(handle);
    throw InputError(path, "abi_version",
                     "plugin was built for plugin ABI " + std::to_string(abi) + ", this rummage has ABI " +
                         std::to_string(RUMMAGE_PLUGIN_ABI_VERSION) + "; rebuild it against this version");
  }
  // Register into a scratch registry first so a duplicate name leaves the real one untouched.
  PolicyRegistry staged;
  for (const PolicyInfo& existing : registry.policies()) staged.Register(existing, registry.OriginOf(existing.name));
  const size_t before = staged.policies().size();
  try {
    info->register_policies(&staged);
  } catch (const InputError& e) {
    throw InputError(path, e.field(), "plugin '" + std::string(info->name ? info->name : "?") +
                                          "' registers a duplicate or invalid policy (" + e.what() + ")");
  } catch (const std::exception& e) {
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, std::string("plugin registration failed: ") + e.what());
  } catch (...) {
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT,
                     "plugin registration failed: it threw something that is not a std::exception");
  }
  for (size_t i = before; i < staged.policies().size(); ++i) registry.Register(staged.policies()[i], path);
}

}  // namespace rummage
