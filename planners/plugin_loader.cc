#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include <filesystem>

#include "core/error.h"
#include "planners/plugin.h"

namespace rummage {

namespace {

// Whether the file at path already registered policies here (the same --plugin given twice, perhaps spelled
// differently): loading it again would clash with itself.
bool AlreadyLoaded(const std::string& path, const PolicyRegistry& registry) {
  std::error_code error;
  for (const PolicyInfo& p : registry.policies()) {
    const std::string& origin = registry.OriginOf(p.name);
    if (origin != "built-in" && std::filesystem::equivalent(origin, path, error)) return true;
  }
  return false;
}

}  // namespace

void LoadPolicyPlugin(const std::string& path, PolicyRegistry& registry) {
  if (AlreadyLoaded(path, registry)) return;
  // dlopen searches the library path for a name without a '/', never the current folder: a plugin file there is
  // what a user means.
  const bool bare = path.find('/') == std::string::npos;
  const std::string file = bare && std::filesystem::is_regular_file(path) ? "./" + path : path;
  // RTLD_LOCAL: two plugins may use the same internal symbol names. The handle is kept for the process lifetime
  // because the registered factories live in the library.
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw InputError(path, "", std::string("cannot load plugin: ") + (why ? why : "unknown dlopen error") +
                                   (bare ? " (a name without '/' is looked up on the library path and in the current "
                                           "folder; give the plugin's path)"
                                         : ""));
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
    const std::string plugin = "plugin '" + std::string(info->name ? info->name : "?") + "'";
    const std::string& name = e.field();
    if (registry.Find(name) != nullptr) {
      const std::string& owner = registry.OriginOf(name);
      throw InputError(path, name, plugin + " registers the policy '" + name + "', which " +
                                       (owner == "built-in" ? std::string("is built in") : owner + " already registered"));
    }
    if (staged.Find(name) != nullptr) throw InputError(path, name, plugin + " registers the policy '" + name + "' twice");
    throw InputError(path, name, plugin + " registers an invalid policy: " + e.problem());
  } catch (const std::exception& e) {
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT, std::string("plugin registration failed: ") + e.what());
  } catch (...) {
    throw InputError(path, RUMMAGE_PLUGIN_ENTRY_POINT,
                     "plugin registration failed: it threw something that is not a std::exception");
  }
  for (size_t i = before; i < staged.policies().size(); ++i) registry.Register(staged.policies()[i], path);
}

}  // namespace rummage
