// A Python class as a registered policy (python_policy.h).
#include "python/bindings/python_policy.h"

#include "python/bindings/handles.h"

#include <memory>
#include <stdexcept>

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
    const CallToken call;  // the context handed over goes stale when the call returns
    try {
      instance_.attr("reset")(ContextHandle{&context, call.token()});
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(Describe(e));  // made here, with the GIL: the record gets the text
    }
  }

  Decision Choose(SearchContext& context) override {
    py::gil_scoped_acquire gil;
    const CallToken call;
    py::object decision;
    try {
      decision = instance_.attr("choose")(ContextHandle{&context, call.token()});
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

}  // namespace

void RegisterPythonPolicy(PolicyRegistry& registry, py::object cls, const std::string& name,
                          const std::string& description, const py::list& params, int posterior_samples) {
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
  registry.Register(std::move(info), "python:" + py::str(kept->attr("__module__")).cast<std::string>() + "." +
                                            py::str(kept->attr("__qualname__")).cast<std::string>());
}

}  // namespace rummage::python
