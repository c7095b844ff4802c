#include "cli/python_policies.h"

#include "core/error.h"

#ifdef RUMMAGE_WITH_PYTHON
#include <pybind11/embed.h>

#include <cstdlib>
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

// Where the rummage package is: the build tree's for a rummage run from its build tree, else the installed one
// beside the program (<prefix>/bin/../<python dir>), never both (a stale build tree's module would not match the
// installed libraries).
std::string PackageFolder() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && std::filesystem::equivalent(exe.parent_path(), RUMMAGE_BUILD_BIN_DIR, error)) {
    return RUMMAGE_PYTHON_BUILD_DIR;
  }
  return (exe.parent_path() / ".." / RUMMAGE_PYTHON_DIR).lexically_normal().string();
}

// What Python policies printed is flushed when the program exits (the interpreter is never finalized).
void FlushPythonOutput() {
  const PyGILState_STATE state = PyGILState_Ensure();
  PyRun_SimpleString("import sys\nsys.stdout.flush()\nsys.stderr.flush()\n");
  PyGILState_Release(state);
}

}  // namespace

void LoadPythonPolicies(const std::vector<std::string>& specs, PolicyRegistry& registry) {
  if (specs.empty()) return;
  static bool started = false;
  if (!started) {
    // No Python signal handlers: Ctrl-C stays the program's (bench run stops and keeps what it finished). Never
    // finalized: Python policies may be made until the program ends.
    py::initialize_interpreter(/*init_signal_handlers=*/false);
    PyEval_SaveThread();  // no thread holds the GIL between calls: trials take it when they need it
    std::atexit(FlushPythonOutput);
    started = true;
  }
  const py::gil_scoped_acquire gil;
  const auto fail = [](const std::string& spec, const std::string& problem) {
    throw InputError("--python-policy", spec, problem);
  };
  py::module_ rummage;
  try {
    py::list path = py::module_::import("sys").attr("path");
    path.insert(0, PackageFolder());
    path.insert(0, "");  // the user's modules in the current folder first, as `python3 -m` finds them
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
    } catch (const InputError&) {
      throw;  // a taken name, already worded
    } catch (const std::exception& e) {  // a bad parameter declaration (py::value_error, py::cast_error)
      fail(spec, e.what());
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
