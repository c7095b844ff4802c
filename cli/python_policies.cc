#include "cli/python_policies.h"

#include "core/error.h"

#ifdef RUMMAGE_WITH_PYTHON
#include <pybind11/embed.h>

#include <filesystem>

#include "python/bindings/python_policy.h"
#endif

namespace rummage::cli {

#ifdef RUMMAGE_WITH_PYTHON
namespace py = pybind11;

namespace {

std::string Text(const py::error_already_set& e) {
  try {
    return py::str(e.type().attr("__name__")).cast<std::string>() + ": " + py::str(e.value()).cast<std::string>();
  } catch (...) {
    return "a Python error";
  }
}

// Where the rummage package is: beside an installed rummage (<prefix>/bin/../<python dir>), else the build tree's.
std::vector<std::string> PackageFolders() {
  std::vector<std::string> folders;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) folders.push_back((exe.parent_path() / ".." / RUMMAGE_PYTHON_DIR).lexically_normal().string());
  folders.push_back(RUMMAGE_PYTHON_BUILD_DIR);
  return folders;
}

}  // namespace

void LoadPythonPolicies(const std::vector<std::string>& specs, PolicyRegistry& registry) {
  if (specs.empty()) return;
  static bool started = false;
  if (!started) {
    py::initialize_interpreter();  // never finalized: Python policies may be made until the program ends
    PyEval_SaveThread();           // no thread holds the GIL between calls: trials take it when they need it
    started = true;
  }
  const py::gil_scoped_acquire gil;
  const auto fail = [](const std::string& spec, const std::string& problem) {
    throw InputError("--python-policy", spec, problem);
  };
  py::module_ rummage;
  try {
    py::list path = py::module_::import("sys").attr("path");
    for (const std::string& folder : PackageFolders()) path.insert(0, folder);
    path.insert(0, "");  // modules in the current folder, as `python3 -m` finds them
    rummage = py::module_::import("rummage");
  } catch (const py::error_already_set& e) {
    fail(specs.front(), "cannot import the rummage module: " + Text(e));
  }
  for (const std::string& spec : specs) {
    const size_t colon = spec.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
      fail(spec, "expected module:Class (e.g. my_policies:Greedy), not '" + spec + "'");
    }
    try {
      const py::object cls = py::module_::import(spec.substr(0, colon).c_str()).attr(spec.substr(colon + 1).c_str());
      const py::tuple described = rummage.attr("policy").attr("describe")(cls);
      python::RegisterPythonPolicy(registry, cls, described[0].cast<std::string>(), described[1].cast<std::string>(),
                                   described[2].cast<py::list>(), described[3].cast<int>());
    } catch (const py::error_already_set& e) {
      fail(spec, Text(e));
    }
  }
}

#else

void LoadPythonPolicies(const std::vector<std::string>& specs, PolicyRegistry& registry) {
  (void)registry;
  if (!specs.empty()) {
    throw InputError("--python-policy", specs.front(),
                     "this rummage was built without Python (RUMMAGE_BUILD_PYTHON=OFF): no Python policies");
  }
}

#endif

}  // namespace rummage::cli
