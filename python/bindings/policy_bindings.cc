// Policies across the language line: a Python class registered as a policy (PythonPolicy runs it for the C++
// episode loop), and any registered policy made from Python (to drive an environment with a C++ policy).
//
// The GIL: a Python policy's calls take the GIL for their duration and give it back, so trials of C++ policies on
// other threads run on without it (bench.run releases the GIL for the whole run).
#include <pybind11/stl.h>

#include <memory>

#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace rummage::python {
namespace {

// "ValueError: the message" from a Python exception caught with the GIL held.
std::string Describe(const py::error_already_set& e) {
  std::string type = "exception";
  try {
    type = py::str(e.type().attr("__name__")).cast<std::string>();
  } catch (...) {
  }
  std::string message;
  try {
    message = py::str(e.value()).cast<std::string>();
  } catch (...) {
  }
  return message.empty() ? type : type + ": " + message;
}

class PythonPolicy final : public Policy {
 public:
  PythonPolicy(py::object instance, PosteriorOptions posterior)
      : instance_(std::move(instance)), posterior_(posterior) {}
  ~PythonPolicy() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  void Reset(SearchContext& context) override {
    py::gil_scoped_acquire gil;
    try {
      instance_.attr("reset")(py::cast(&context, py::return_value_policy::reference));
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(Describe(e));  // made here, with the GIL: the record gets the text
    }
  }

  Decision Choose(SearchContext& context) override {
    py::gil_scoped_acquire gil;
    py::object decision;
    try {
      decision = instance_.attr("choose")(py::cast(&context, py::return_value_policy::reference));
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(Describe(e));
    }
    if (!py::isinstance<Decision>(decision)) {
      throw std::runtime_error("choose() returned " +
                               py::str(decision.get_type().attr("__name__")).cast<std::string>() +
                               ", not a rummage.Decision");
    }
    return decision.cast<Decision>();
  }

  PosteriorOptions posterior_options() const override { return posterior_; }

 private:
  py::object instance_;
  PosteriorOptions posterior_;
};

ParamSpec ToSpec(const py::handle& p) {
  ParamSpec spec;
  spec.name = p.attr("name").cast<std::string>();
  const std::string type = p.attr("type").cast<std::string>();
  if (type == "int") {
    spec.type = ParamSpec::Type::kInt;
  } else if (type == "float") {
    spec.type = ParamSpec::Type::kDouble;
  } else if (type == "bool") {
    spec.type = ParamSpec::Type::kBool;
  } else {
    throw py::value_error("parameter '" + spec.name + "': type must be 'int', 'float' or 'bool', not '" + type + "'");
  }
  spec.default_value = p.attr("default").cast<double>();
  spec.min = p.attr("min").cast<double>();
  spec.max = p.attr("max").cast<double>();
  spec.doc = p.attr("doc").cast<std::string>();
  return spec;
}

py::object ParamValue(const ParamSpec& spec, double value) {
  switch (spec.type) {
    case ParamSpec::Type::kInt:
      return py::int_(static_cast<long long>(value));
    case ParamSpec::Type::kBool:
      return py::bool_(value != 0.0);
    case ParamSpec::Type::kDouble:
      break;
  }
  return py::float_(value);
}

// A registered policy made from Python, to drive an environment with (its Reset and Choose, nothing more).
class MadePolicy {
 public:
  MadePolicy(std::string name, std::unique_ptr<Policy> policy) : name_(std::move(name)), policy_(std::move(policy)) {}
  void Reset(SearchContext& context) {
    CheckTruth(context);
    policy_->Reset(context);
  }
  Decision Choose(SearchContext& context) {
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
        if (posterior_samples < 10 || posterior_samples > 100000) {
          throw py::value_error("policy '" + name + "': posterior_samples must be in [10, 100000], not " +
                                std::to_string(posterior_samples));
        }
        PolicyInfo info;
        info.name = name;
        info.description = description;
        for (const py::handle& p : params) info.params.push_back(ToSpec(p));
        PosteriorOptions posterior = Policy::DefaultPosteriorOptions();
        posterior.num_samples = posterior_samples;
        const std::vector<ParamSpec> specs = info.params;
        // The class is kept for the life of the process, as the registry is.
        auto* kept = new py::object(std::move(cls));
        info.create = [kept, specs, posterior](const PolicyParams& values) -> std::unique_ptr<Policy> {
          py::gil_scoped_acquire gil;
          py::dict kwargs;
          for (const ParamSpec& spec : specs) kwargs[py::str(spec.name)] = ParamValue(spec, values.Double(spec.name));
          try {
            return std::make_unique<PythonPolicy>((*kept)(**kwargs), posterior);
          } catch (const py::error_already_set& e) {
            throw std::runtime_error("constructing the policy failed: " + Describe(e));
          }
        };
        Policies().Register(std::move(info), "python:" + py::str(kept->attr("__module__")).cast<std::string>() + "." +
                                                  py::str(kept->attr("__qualname__")).cast<std::string>());
      },
      py::arg("cls"), py::arg("name"), py::arg("description"), py::arg("params"), py::arg("posterior_samples"));

  py::class_<MadePolicy>(m, "CppPolicy", "A registered policy made from Python (rummage.make_policy).")
      .def("reset", &MadePolicy::Reset, py::arg("context"), py::call_guard<py::gil_scoped_release>())
      .def("choose", &MadePolicy::Choose, py::arg("context"), py::call_guard<py::gil_scoped_release>())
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
