// The suite runner and the report from Python: rummage.bench.run / rummage.bench.report (python/rummage/bench.py).
#include <pybind11/stl.h>

#include "benchmark/runner/report.h"
#include "benchmark/runner/suite_runner.h"
#include "benchmark/runner/trial_env.h"
#include "python/bindings/bindings.h"
#include "python/bindings/suites.h"

namespace py = pybind11;

namespace rummage::python {
namespace {

py::object FromJson(const nlohmann::json& json) { return py::module_::import("json").attr("loads")(json.dump()); }

}  // namespace

void BindBench(py::module_& m) {
  // For benchmark/python/env_throughput.py: the C++ loop over the same trials a Python loop drives through
  // rummage.make, so the two can be timed side by side. RunEpisode on each trial's world as the runner builds it.
  m.def(
      "_cpp_episodes",
      [](const std::string& suite_id, const std::string& policy, const std::vector<int>& trials) {
        const std::shared_ptr<const Suite> suite = LoadSharedSuite(suite_id);
        py::gil_scoped_release release;
        const SuiteSetup setup(*suite, Policies());
        const std::vector<EvalTrial> set = EvalSet(setup);
        const PolicyParams params = Policies().ValidateParams(policy, nlohmann::json(), "_cpp_episodes", "policy");
        size_t decisions = 0;
        for (int t : trials) {
          const EvalTrial& trial = set.at(static_cast<size_t>(t));
          TrialWorld world = BuildTrialWorld(setup, TrialKey{trial.domain, trial.target, 0});
          const std::unique_ptr<Policy> made = Policies().Create(policy, params);
          SearchBelief belief(setup.prior, suite->catalog, world.domain->containers, made->posterior_options());
          Rng rng(trial.seed);
          EpisodeOptions options;
          options.max_removals = suite->max_removals;
          const SearchTask task(suite->targets[static_cast<size_t>(trial.target)].type, world.domain.get());
          decisions += RunEpisode(*world.world, *made, belief, task, rng, options).planning_ms.size();
        }
        return decisions;
      },
      py::arg("suite"), py::arg("policy"), py::arg("trials"));
  m.def(
      "_run_suite",
      [](const std::string& suite_id, const std::string& out, const std::optional<std::string>& policies_json,
         int threads, bool progress, size_t stop_after) {
        std::optional<nlohmann::json> policies;
        if (policies_json) policies = nlohmann::json::parse(*policies_json);
        const std::shared_ptr<const Suite> suite = LoadSharedSuite(suite_id, policies);
        RunOptions options;
        options.output_dir = out;
        options.threads = threads;
        options.progress = progress;
        options.stop_after = stop_after;
        ThrowIfProblem(options.Problem(), "bench.run");
        RunSummary summary;
        {
          // Trials of C++ policies run without the GIL; a Python policy's calls take it (policy_bindings.cc).
          py::gil_scoped_release release;
          summary = RunSuite(*suite, Policies(), options);
        }
        py::dict d;
        d["total"] = summary.total;
        d["already_done"] = summary.already_done;
        d["ran"] = summary.ran;
        d["interrupted"] = summary.interrupted;
        d["seconds"] = summary.seconds;
        d["outcomes"] = FromJson(summary.outcomes.ToJson());
        d["task_id"] = suite->id;
        d["suite_hash"] = suite->Hash();
        return d;
      },
      py::arg("suite"), py::arg("out"), py::arg("policies_json"), py::arg("threads"), py::arg("progress"),
      py::arg("stop_after"));
  m.def(
      "_report",
      [](const std::string& dir, bool plots) {
        ReportOptions options;
        options.dir = dir;
        options.plots = plots;
        nlohmann::json summary;
        {
          py::gil_scoped_release release;
          summary = WriteReport(options);
        }
        return FromJson(summary);
      },
      py::arg("dir"), py::arg("plots"));
}

}  // namespace rummage::python
