#include "core/data_paths.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/json_io.h"
#include "core/task_id.h"

namespace rummage {
namespace {

namespace fs = std::filesystem;

bool HoldsData(const fs::path& root) {
  std::error_code error;
  return fs::is_directory(root / "benchmark" / "suites", error) && fs::is_directory(root / "models", error);
}

// This program's folder, from /proc/self/exe (the tests and the CLI alike).
std::optional<fs::path> ExecutableFolder() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  return exe.parent_path();
}

// The folder of the shared library this code is in (<prefix>/lib for an installed one), for programs that are not
// rummage's own: Python, which loads the libraries through the module.
std::optional<fs::path> LibraryFolder() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&HoldsData), &info) == 0 || info.dli_fname == nullptr) return std::nullopt;
  std::error_code error;
  const fs::path library = fs::canonical(info.dli_fname, error);
  if (error) return std::nullopt;
  return library.parent_path();
}

constexpr const char* kSuitesFolder = "benchmark/suites";

}  // namespace

std::optional<std::string> DataRoot() {
  if (const char* forced = std::getenv("RUMMAGE_DATA_DIR"); forced != nullptr && *forced != '\0') {
    return fs::path(forced).lexically_normal().string();
  }
  // Installed: the library this code is in, <prefix>/lib beside <prefix>/share/rummage (right for python3 too,
  // whose executable says nothing about where rummage is); then the program's folder, <prefix>/bin.
  if (const std::optional<fs::path> here = LibraryFolder()) {
    for (const char* up : {"..", "../.."}) {  // <prefix>/lib, or a multiarch <prefix>/lib/x86_64-linux-gnu
      const fs::path share = (*here / up / "share" / "rummage").lexically_normal();
      if (HoldsData(share)) return share.string();
    }
  }
  if (const std::optional<fs::path> here = ExecutableFolder()) {
    const fs::path share = (*here / ".." / "share" / "rummage").lexically_normal();
    if (HoldsData(share)) return share.string();
  }
  // Run from the build tree: the source tree it was built from.
  const fs::path source(RUMMAGE_SOURCE_TREE);
  if (HoldsData(source)) return source.string();
  return std::nullopt;
}

std::string ResolveBesideOrShipped(const std::string& relative, const std::string& file) {
  const fs::path path(relative);
  if (path.is_absolute()) return relative;
  const std::string beside = (fs::path(file).parent_path() / path).lexically_normal().string();
  std::error_code error;
  if (fs::exists(beside, error)) return beside;
  if (const std::optional<std::string> root = DataRoot()) {
    const std::string shipped = (fs::path(*root) / kSuitesFolder / path).lexically_normal().string();
    if (fs::exists(shipped, error)) return shipped;
  }
  return beside;
}

std::vector<std::string> ShippedSuiteNames() {
  std::vector<std::string> names;
  const std::optional<std::string> root = DataRoot();
  if (!root) return names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(fs::path(*root) / kSuitesFolder, error)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<ShippedTask> ShippedTasks() {
  std::vector<ShippedTask> tasks;
  const std::optional<std::string> root = DataRoot();
  if (!root) return tasks;
  for (const std::string& name : ShippedSuiteNames()) {
    const std::string path = (fs::path(*root) / kSuitesFolder / (name + ".json")).string();
    const nlohmann::json json = ReadJsonFile(path);
    if (json.is_object() && json.contains("id") && json["id"].is_string()) {
      tasks.push_back({json["id"].get<std::string>(), path});
    }
  }
  std::sort(tasks.begin(), tasks.end(), [](const ShippedTask& a, const ShippedTask& b) { return a.id < b.id; });
  return tasks;
}

namespace {

// name_or_path looks like a task id (a namespace, '/', a name, no file of that name): the shipped suite with it.
std::string FindTask(const std::string& text, const std::string& source) {
  const std::vector<ShippedTask> tasks = ShippedTasks();
  for (const ShippedTask& task : tasks) {
    if (task.id == text) return task.path;
  }
  const std::optional<TaskId> wanted = ParseTaskId(text);
  std::optional<TaskId> newest;  // the highest shipped version of the name asked for
  std::vector<std::string> ids;
  for (const ShippedTask& task : tasks) {
    ids.push_back(task.id);
    const std::optional<TaskId> id = ParseTaskId(task.id);
    if (wanted && id && id->name == wanted->name && (!newest || id->version > newest->version)) newest = id;
  }
  if (newest) {
    throw InputError(source, "", "task '" + text + "' is not available: " +
                                     (wanted->version < newest->version
                                          ? "what the suite measures changed since, and its current version is '"
                                          : "the newest version is '") +
                                     newest->ToString() + "'");
  }
  std::string closest;
  for (const std::string& id : ClosestIds(text, ids)) closest += (closest.empty() ? "" : ", ") + id;
  std::string all;
  for (const std::string& id : ids) all += (all.empty() ? "" : ", ") + id;
  throw InputError(source, "", "unknown task '" + text + "' (" +
                                   (closest.empty() ? "known: " + all : "did you mean " + closest + "?") + ")");
}

bool LooksLikeTaskId(const std::string& text) {
  const size_t slash = text.find('/');
  return slash != std::string::npos && slash > 0 && text.find('/', slash + 1) == std::string::npos &&
         text.find(".json") == std::string::npos && text.size() < 256 && text[0] != '.';
}

}  // namespace

std::string FindSuite(const std::string& name_or_path, const std::string& source) {
  std::error_code error;
  if (fs::is_regular_file(name_or_path, error)) return name_or_path;
  if (LooksLikeTaskId(name_or_path)) return FindTask(name_or_path, source);
  const bool bare = name_or_path.find('/') == std::string::npos && !name_or_path.empty() && name_or_path.size() < 256;
  if (bare) {
    const std::string stem = fs::path(name_or_path).extension() == ".json" ? fs::path(name_or_path).stem().string()
                                                                           : name_or_path;
    if (const std::optional<std::string> root = DataRoot()) {
      const fs::path shipped = fs::path(*root) / kSuitesFolder / (stem + ".json");
      if (fs::is_regular_file(shipped, error)) return shipped.string();
    }
  }
  std::string known;
  for (const std::string& name : ShippedSuiteNames()) known += (known.empty() ? "" : ", ") + name;
  throw InputError(source, "", "no suite file '" + name_or_path + "'" +
                                   (known.empty() ? std::string(" (and no shipped suites found: set RUMMAGE_DATA_DIR)")
                                                  : " and no shipped suite of that name (shipped: " + known + ")"));
}

}  // namespace rummage
