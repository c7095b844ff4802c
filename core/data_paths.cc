#include "core/data_paths.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/error.h"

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

constexpr const char* kSuitesFolder = "benchmark/suites";

}  // namespace

std::optional<std::string> DataRoot() {
  if (const char* forced = std::getenv("RUMMAGE_DATA_DIR"); forced != nullptr && *forced != '\0') {
    return fs::path(forced).lexically_normal().string();
  }
  // Installed: <prefix>/bin/rummage (or <prefix>/lib/...) beside <prefix>/share/rummage.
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

std::string FindSuite(const std::string& name_or_path, const std::string& source) {
  std::error_code error;
  if (fs::is_regular_file(name_or_path, error)) return name_or_path;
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
