// VectorEnv: n environments stepped on C++ worker threads with the GIL released (benchmark/runner/vector_env.h).
// rummage/vector.py gives it Gymnasium's vector conventions (batched arrays, infos as arrays with "_key" masks).
#include <pybind11/stl.h>

#include "benchmark/runner/vector_env.h"
#include "python/bindings/bindings.h"
#include "python/bindings/handles.h"
#include "python/bindings/suites.h"

namespace py = pybind11;

namespace rummage::python {
namespace {

py::dict EndedEpisode(const EpisodeResult& result) {
  py::dict d;
  d["status"] = std::string(EpisodeStatusName(result.status));
  d["removals"] = static_cast<int>(result.removals.size());
  d["looks"] = result.looks;
  d["cost"] = result.cost;
  d["refusals"] = result.refusals;
  if (!result.detail.empty()) d["detail"] = result.detail;
  return d;
}

class VectorEnv {
 public:
  VectorEnv(const std::string& id, int n) : suite_(LoadSharedSuite(id)) {
    py::gil_scoped_release release;
    envs_ = std::make_unique<VectorTrialEnv>(*suite_, Policies(), n);
  }

  py::tuple Reset(std::optional<uint64_t> seed) {
    Open();
    const InUse in_use(busy_);
    std::vector<EnvObservation> obs;
    {
      py::gil_scoped_release release;
      envs_->Reset(seed);
      obs = envs_->Observe();
    }
    py::list infos;
    for (int i = 0; i < envs_->size(); ++i) infos.append(InfoDict(envs_->env(i), nullptr));
    return py::make_tuple(Batch(obs), infos);
  }

  py::tuple Step(const std::vector<long long>& actions) {
    Open();
    const InUse in_use(busy_);
    std::vector<int> chosen;
    for (long long a : actions) {
      if (a < 0 || a >= envs_->env(0).num_actions()) {
        throw py::value_error("step(actions): action " + std::to_string(a) + " is outside the action space [0, " +
                              std::to_string(envs_->env(0).num_actions()) + ")");
      }
      chosen.push_back(static_cast<int>(a));
    }
    VectorTrialEnv::Stepped stepped;
    std::vector<EnvObservation> obs;
    {
      py::gil_scoped_release release;
      stepped = envs_->Step(chosen);
      obs = envs_->Observe();
    }
    py::list rewards, terminated, truncated, infos;
    for (int i = 0; i < envs_->size(); ++i) {
      const EnvStepResult& r = stepped.results[static_cast<size_t>(i)];
      rewards.append(r.reward);
      terminated.append(r.terminated);
      truncated.append(r.truncated);
      const bool ended = stepped.final[static_cast<size_t>(i)].has_value();
      // An ended episode's step: its info is the ended episode's; the new one's mask comes with the new observation.
      py::dict info = InfoDict(envs_->env(i), ended ? nullptr : &r);
      if (ended) {
        const EnvObservation& last = *stepped.final[static_cast<size_t>(i)];
        info["final_obs"] = ObservationArrays(envs_->env(i), {&last}, false);
        py::dict final_info = EndedEpisode(stepped.final_results[static_cast<size_t>(i)]);
        if (r.refused) final_info["refusal"] = std::string(RefusalName(r.refusal));
        info["final_info"] = final_info;
      }
      infos.append(info);
    }
    return py::make_tuple(Batch(obs), rewards, terminated, truncated, infos);
  }

  void Close() {
    const InUse in_use(busy_);
    py::gil_scoped_release release;
    envs_.reset();
  }
  bool closed() const { return envs_ == nullptr; }
  VectorTrialEnv& envs() {
    Open();
    return *envs_;
  }

 private:
  void Open() const {
    if (!envs_) throw std::logic_error("the vector environment is closed");
  }
  py::dict Batch(const std::vector<EnvObservation>& obs) {
    std::vector<const EnvObservation*> all;
    for (const EnvObservation& o : obs) all.push_back(&o);
    return ObservationArrays(envs_->env(0), all, true);
  }

  std::shared_ptr<const Suite> suite_;
  std::unique_ptr<VectorTrialEnv> envs_;
  bool busy_ = false;  // a call runs with the GIL released (set and cleared with it held)
};

}  // namespace

void BindVectorEnv(py::module_& m) {
  py::class_<VectorEnv>(m, "VectorTrialEnv", "n environments stepped on threads (use rummage.VectorEnv).")
      .def(py::init<const std::string&, int>(), py::arg("id"), py::arg("n"))
      .def("reset", &VectorEnv::Reset, py::arg("seed") = py::none())
      .def("step", &VectorEnv::Step, py::arg("actions"))
      .def("close", &VectorEnv::Close)
      .def_property_readonly("closed", &VectorEnv::closed)
      .def_property_readonly("num_envs", [](VectorEnv& v) { return v.envs().size(); })
      .def_property_readonly("num_actions", [](VectorEnv& v) { return v.envs().env(0).num_actions(); })
      .def_property_readonly("max_objects", [](VectorEnv& v) { return v.envs().env(0).max_objects(); })
      .def_property_readonly("num_containers", [](VectorEnv& v) { return v.envs().env(0).num_containers(); })
      .def_property_readonly("num_types", [](VectorEnv& v) { return v.envs().env(0).num_types(); })
      .def_property_readonly("max_extent", [](VectorEnv& v) { return v.envs().env(0).max_extent(); })
      .def_property_readonly("grid_shape", [](VectorEnv& v) { return v.envs().env(0).grid_shape(); })
      .def_property_readonly("task_id", [](VectorEnv& v) { return v.envs().env(0).suite().id; });
}

}  // namespace rummage::python
