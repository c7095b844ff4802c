// Registries, task ids and evaluation sets.
#include <pybind11/stl.h>

#include "benchmark/runner/trial_env.h"
#include "core/data_paths.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/plugin.h"
#include "python/bindings/bindings.h"
#include "python/bindings/suites.h"

namespace py = pybind11;

namespace rummage::python {

PolicyRegistry& Policies() {
  static PolicyRegistry* registry = [] {
    auto* r = new PolicyRegistry;  // lives as long as the process: Python policies may be destroyed at exit
    RegisterBuiltinPolicies(*r);
    return r;
  }();
  return *registry;
}

const WorldRegistry& Worlds() {
  static const WorldRegistry* registry = [] {
    auto* r = new WorldRegistry;
    RegisterShelfWorld(*r);
    RegisterMujocoWorld(*r);
    return r;
  }();
  return *registry;
}

std::shared_ptr<const Suite> LoadSharedSuite(const std::string& id_or_path, const std::optional<nlohmann::json>& policies) {
  return std::make_shared<const Suite>(LoadSuite(id_or_path, Policies(), Worlds(), policies ? &*policies : nullptr));
}

namespace {

py::dict TrialDict(const EvalTrial& t) {
  py::dict d;
  d["index"] = t.index;
  d["domain"] = t.domain;
  d["target"] = t.target_name;
  d["target_label"] = t.target_label;
  d["world_seed"] = t.world_seed;
  d["seed"] = t.seed;
  return d;
}

}  // namespace

void BindRegistries(py::module_& m) {
  m.def(
      "registry",
      [] {
        std::vector<std::string> ids;
        for (const ShippedTask& task : ShippedTasks()) ids.push_back(task.id);
        return ids;
      },
      "The shipped task ids ('rummage/paper-fig4-v1', ...), sorted.");
  m.def(
      "suite_path", [](const std::string& id_or_path) { return FindSuite(id_or_path, id_or_path); },
      py::arg("id"), "The suite file a task id, shipped suite name or path names (InputError for an unknown one).");
  m.def(
      "eval_set",
      [](const std::string& id_or_path) {
        const std::shared_ptr<const Suite> suite = LoadSharedSuite(id_or_path);
        const SuiteSetup setup(*suite, Policies());
        py::list trials;
        for (const EvalTrial& t : EvalSet(setup)) trials.append(TrialDict(t));
        return trials;
      },
      py::arg("id"),
      "The frozen evaluation set of a task: one dict per (domain, target) with the seeds its trials start from.");
  m.def(
      "suite_info",
      [](const std::string& id_or_path) {
        const std::shared_ptr<const Suite> suite = LoadSharedSuite(id_or_path);
        py::dict d;
        d["id"] = suite->id;
        d["name"] = suite->name;
        d["path"] = suite->path;
        d["hash"] = suite->Hash();
        d["world"] = suite->world->name();
        d["trials"] = suite->trials;
        py::list targets, policies;
        for (const SuiteTarget& t : suite->targets) targets.append(t.name);
        for (const SuitePolicy& p : suite->policies) policies.append(p.label);
        d["targets"] = targets;
        d["policies"] = policies;
        d["types"] = [&] {
          py::list types;
          for (const ObjectType& t : suite->catalog.types()) types.append(t.name);
          return types;
        }();
        return d;
      },
      py::arg("id"), "What a suite is: id, name, file, hash, world, trials, targets, policies, catalog types.");
  m.def(
      "policies",
      [] {
        py::list out;
        for (const PolicyInfo& info : Policies().policies()) {
          py::dict d;
          d["name"] = info.name;
          d["description"] = info.description;
          d["origin"] = Policies().OriginOf(info.name);
          py::list params;
          for (const ParamSpec& p : info.params) {
            py::dict pd;
            pd["name"] = p.name;
            pd["type"] = p.type == ParamSpec::Type::kInt ? "int" : p.type == ParamSpec::Type::kBool ? "bool" : "float";
            pd["default"] = p.default_value;
            pd["min"] = p.min;
            pd["max"] = p.max;
            pd["doc"] = p.doc;
            params.append(pd);
          }
          d["params"] = params;
          out.append(d);
        }
        return out;
      },
      "The registered policies (built-in, plugins, Python) with their typed parameters.");
  m.def(
      "load_plugin", [](const std::string& path) { LoadPolicyPlugin(path, Policies()); }, py::arg("path"),
      "Loads a C++ policy plugin (a shared library, planners/plugin.h) into this process's registry.");
}

}  // namespace rummage::python
