// Policies across the language line: a Python class registered as a policy (python_policy.h), and any registered
// policy made from Python (to drive an environment with a C++ policy).
#include <pybind11/stl.h>

#include <memory>

#include "python/bindings/bindings.h"
#include "python/bindings/handles.h"
#include "python/bindings/python_policy.h"

namespace py = pybind11;

namespace rummage::python {
namespace {

// A registered policy made from Python, to drive an environment with (its Reset and Choose, nothing more).
class MadePolicy {
 public:
  MadePolicy(std::string name, std::unique_ptr<Policy> policy) : name_(std::move(name)), policy_(std::move(policy)) {}
  void Reset(const ContextHandle& handle) {
    SearchContext& context = handle.get();
    CheckTruth(context);
    policy_->Reset(context);  // with the GIL held: no other Python thread may close the environment meanwhile
  }
  Decision Choose(const ContextHandle& handle) {
    SearchContext& context = handle.get();
    CheckTruth(context);
    return policy_->Choose(context);
  }
  int samples() const { return policy_->posterior_options().num_samples; }

 private:
  // An environment's context never holds the truth (the agent must not see it); a policy that needs it (the
  // oracle) runs only in suites.
  void CheckTruth(const SearchContext& context) const {
    if (policy_->needs_ground_truth() && context.truth == nullptr) {
      throw std::invalid_argument("policy '" + name_ +
                                  "' needs the ground truth, which this context does not give (run it in a suite)");
    }
  }
  std::string name_;
  std::unique_ptr<Policy> policy_;
};

}  // namespace

void BindPolicies(py::module_& m) {
  m.def(
      "_register_python_policy",
      [](py::object cls, const std::string& name, const std::string& description, const py::list& params,
         int posterior_samples) {
        RegisterPythonPolicy(Policies(), std::move(cls), name, description, params, posterior_samples);
      },
      py::arg("cls"), py::arg("name"), py::arg("description"), py::arg("params"), py::arg("posterior_samples"));

  py::class_<MadePolicy>(m, "CppPolicy", "A registered policy made from Python (rummage.make_policy).")
      .def("reset", &MadePolicy::Reset, py::arg("context"))
      .def("choose", &MadePolicy::Choose, py::arg("context"))
      .def_property_readonly("posterior_samples", &MadePolicy::samples);

  m.def(
      "make_policy",
      [](const std::string& name, const py::dict& params) {
        Policies().Require(name, "make_policy", "name");
        const nlohmann::json json = nlohmann::json::parse(py::module_::import("json").attr("dumps")(params).cast<std::string>());
        const PolicyParams values = Policies().ValidateParams(name, json, "make_policy", "params");
        return MadePolicy(name, Policies().Create(name, values));
      },
      py::arg("name"), py::arg("params") = py::dict(),
      "Makes a registered policy (built-in, plugin or Python) with validated parameters.");
}

}  // namespace rummage::python
