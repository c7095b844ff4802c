// rummage bench run SUITE -o DIR [--threads N] [--plugin LIB]... [--python-policy M:C]... [--video TRIALS]   and   rummage bench report DIR [OTHER]
#include <fmt/format.h>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "benchmark/runner/report.h"
#include "benchmark/runner/results_comparison.h"
#include "benchmark/runner/shards.h"
#include "benchmark/runner/slurm.h"
#include "core/atomic_file.h"
#include "benchmark/runner/suite.h"
#include "benchmark/runner/suite_runner.h"
#include "benchmark/runner/trial_selection.h"
#include "benchmark/video/trial_videos.h"
#include "cli/command_common.h"
#include "cli/registries.h"
#include "cli/video_args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/shelf_sim/shelf_world.h"
#include "cli/python_policies.h"
#include "planners/plugin.h"

namespace rummage::cli {

PolicyRegistry MakeRegistry(const std::vector<std::string>& plugins) {
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  for (const std::string& plugin : plugins) LoadPolicyPlugin(plugin, registry);
  return registry;
}

WorldRegistry MakeWorldRegistry() {
  WorldRegistry registry;
  RegisterShelfWorld(registry);
  RegisterMujocoWorld(registry);
  return registry;
}

void RegisterBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmark suites: run trials, report results");
  bench->require_subcommand(1);

  CLI::App* run = bench->add_subcommand("run", "Run (or resume) a suite into a results directory");
  struct RunArgs {
    std::string suite;
    RunOptions options;
    std::vector<std::string> plugins, python_policies, policies;
    std::string video, shard;
    VideoArgs video_args;
    bool json = false, no_progress = false;
  };
  auto run_args = std::make_shared<RunArgs>();
  run->add_option("suite", run_args->suite, "Suite file, or a shipped suite's name: paper-fig4, mujoco-pr2, ...")->required();
  run->add_option("-o,--output", run_args->options.output_dir, "Results directory (resumed if it exists)")->required();
  run->add_option("--threads", run_args->options.threads, "Worker threads (0 = all cores)")->capture_default_str();
  run->add_option("--plugin", run_args->plugins, "Policy plugin shared library (repeatable)");
  run->add_option("--python-policy", run_args->python_policies,
                  "A Python policy, module:Class (a rummage.Policy subclass; the module is looked for in the current "
                  "folder and on PYTHONPATH), run in place of the suite's policies (repeatable)");
  run->add_option("--policy", run_args->policies,
                  "Run this registered policy (default parameters) in place of the suite's (repeatable; before any "
                  "--python-policy)");
  run->add_option("--stop-after", run_args->options.stop_after, "Stop after this many new trials (0 = all)");
  run->add_flag("--no-progress", run_args->no_progress, "No progress bar");
  run->add_flag("--require-gpu", run_args->options.require_gpu,
                "Refuse to run a rendered world in software (e.g. a GPU node that would fall back to llvmpipe)");
  run->add_flag("--json", run_args->json, "Print a JSON summary");
  CLI::Option* video = run->add_option(
      "--video", run_args->video, "Record these trials (e.g. 0-3,17 or all) to DIR/videos/<trial>-<policy>-<target>-<status>.mp4");
  run_args->video_args.AddTo(run, video);
  run->add_option("--shard", run_args->shard,
                  "Run only shard K of N (K/N, from 0) into DIR/shard-K-of-N; `bench merge DIR` joins the shards");
  run->callback([run_args, video] {
    PolicyRegistry registry = MakeRegistry(run_args->plugins);
    const size_t before = registry.policies().size();
    LoadPythonPolicies(run_args->python_policies, registry);
    // --policy and --python-policy name the policies the suite's trials run with, as bench.run(policies=...) does.
    std::optional<nlohmann::json> policies;
    if (!run_args->policies.empty() || !run_args->python_policies.empty()) {
      policies = nlohmann::json::array();
      for (const std::string& name : run_args->policies) policies->push_back({{"name", name}});
      for (size_t i = before; i < registry.policies().size(); ++i) {
        policies->push_back({{"name", registry.policies()[i].name}});
      }
    }
    const Suite suite = LoadSuite(run_args->suite, registry, MakeWorldRegistry(),
                                  policies ? &*policies : nullptr);  // validated before any write
    run_args->options.progress = !run_args->no_progress;
    if (const std::optional<OptionProblem> problem = run_args->options.Problem()) {
      throw InputError(problem->key == "threads" ? "--threads" : "--output", "", problem->message);
    }
    if (!run_args->shard.empty()) run_args->options.shard = ShardSpec::Parse(run_args->shard, "--shard");
    if (video->count() > 0) {  // given, even empty: an empty list is refused, not ignored
      run_args->options.filmed = TrialSelection::Parse(run_args->video, suite.num_trials(), "--video");
      run_args->options.observe =
          MakeTrialVideos(suite, *run_args->options.filmed, run_args->video_args.Options(), run_args->options.output_dir);
    }
    const RunSummary summary = RunSuite(suite, registry, run_args->options);
    const size_t done = summary.already_done + summary.ran;
    if (summary.filmed_already_done > 0) {
      std::cerr << fmt::format("rummage: warning: --video: {} of the selected trials were done before this run and are "
                               "not filmed; film one with `rummage episode {} --trial N -o FILE.mp4`, or run into a "
                               "new results directory\n",
                               summary.filmed_already_done, run_args->suite);
    }
    if (run_args->json) {
      WriteJson({{"suite", suite.name}, {"output", run_args->options.output_dir}, {"total", summary.total},
                 {"already_done", summary.already_done}, {"ran", summary.ran}, {"interrupted", summary.interrupted},
                 {"seconds", summary.seconds}, {"outcomes", summary.outcomes.ToJson()},
                 {"filmed_already_done", summary.filmed_already_done}},
                "-");
    } else {
      std::cout << fmt::format("{}: {} of {} trials done ({} new in {:.1f} s{}) -> {}\n", suite.name, done,
                               summary.total, summary.ran, summary.seconds,
                               summary.ran > 0 ? ": " + summary.outcomes.Text() : "", run_args->options.output_dir);
    }
    if (summary.interrupted) {
      std::cerr << "rummage: interrupted; completed trials are saved, run the same command again to resume\n";
      std::exit(130);
    }
  });

  CLI::App* merge = bench->add_subcommand("merge", "Join a sharded run's shards (DIR/shard-K-of-N) into DIR's results");
  struct MergeArgs {
    std::string dir;
    bool json = false;
  };
  auto merge_args = std::make_shared<MergeArgs>();
  merge->add_option("results", merge_args->dir, "Results directory given to every shard's bench run")->required();
  merge->add_flag("--json", merge_args->json, "Print a JSON summary");
  merge->callback([merge_args] {
    const MergeSummary summary = MergeShards(merge_args->dir);
    if (merge_args->json) {
      WriteJson({{"output", merge_args->dir}, {"shards", summary.shards}, {"trials", summary.trials}}, "-");
    } else {
      std::cout << fmt::format("merged {} shards, {} trials -> {}/trials.jsonl\n", summary.shards, summary.trials,
                               merge_args->dir);
    }
  });

  CLI::App* slurm = bench->add_subcommand("slurm", "Submit a suite's shards not yet complete as a Slurm job array");
  struct SlurmArgs {
    std::string suite, dir;
    SlurmOptions options;
    bool dry_run = false;
  };
  auto slurm_args = std::make_shared<SlurmArgs>();
  slurm->add_option("suite", slurm_args->suite, "Suite file, or a shipped suite's name")->required();
  slurm->add_option("-o,--output", slurm_args->dir, "Results directory (shared by the nodes)")->required();
  slurm->add_option("--shards", slurm_args->options.shards, "Number of shards N (array tasks)")->required();
  slurm->add_option("--partition", slurm_args->options.partition, "Slurm partition");
  slurm->add_option("--time", slurm_args->options.time, "Time limit per task, e.g. 02:00:00");
  slurm->add_option("--cpus-per-task", slurm_args->options.cpus_per_task, "CPUs (and threads) per shard")
      ->capture_default_str();
  slurm->add_option("--gpus-per-task", slurm_args->options.gpus_per_task, "GPUs per shard")->capture_default_str();
  slurm->add_option("--max-running", slurm_args->options.max_running, "At most this many shards at once (0 = no limit)");
  slurm->add_option("--plugin", slurm_args->options.plugins, "Policy plugin shared library (repeatable)");
  slurm->add_flag("--require-gpu", slurm_args->options.require_gpu, "Each shard refuses to render in software");
  slurm->add_flag("--dry-run", slurm_args->dry_run, "Print the job script; submit nothing");
  slurm->callback([slurm_args] {
    SlurmArgs& a = *slurm_args;
    const PolicyRegistry registry = MakeRegistry(a.options.plugins);
    const Suite loaded = LoadSuite(a.suite, registry, MakeWorldRegistry());  // a bad suite fails here, not on every node
    if (const std::optional<OptionProblem> problem = a.options.Problem()) {
      throw InputError("--" + problem->key, "", problem->message);
    }
    const auto absolute = [](const std::string& p) { return std::filesystem::absolute(p).lexically_normal().string(); };
    const std::string dir = absolute(a.dir), suite = absolute(loaded.path);
    if (dir.find_first_of(" \t\n%'\"") != std::string::npos) {
      throw InputError("--output", "", "the results path goes into #SBATCH lines: no spaces, quotes or %");
    }
    for (std::string& plugin : a.options.plugins) plugin = absolute(plugin);
    const std::vector<int> left = IncompleteShards(dir, a.options.shards);
    if (left.empty()) {
      std::cout << fmt::format("all {} shards are complete: rummage bench merge {}\n", a.options.shards, a.dir);
      return;
    }
    const std::string script = SlurmScript(std::filesystem::read_symlink("/proc/self/exe").string(), suite, dir,
                                           "rummage-" + std::filesystem::path(a.suite).stem().string(), a.options, left);
    if (a.dry_run) {
      std::cout << script;
      return;
    }
    const std::string script_path = dir + "/slurm/array.sbatch";
    std::error_code made;
    std::filesystem::create_directories(dir + "/slurm", made);
    if (made) throw InputError(dir + "/slurm", "", "cannot make the folder: " + made.message());
    WriteFileAtomically(script_path, script);
    FILE* pipe = ::popen(("sbatch --parsable '" + script_path + "' 2>&1").c_str(), "r");
    if (pipe == nullptr) throw InputError("sbatch", "", "cannot run it");
    std::string output;
    char buffer[256];
    while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
    const int status = ::pclose(pipe);
    while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back()))) output.pop_back();
    if (status != 0) {
      std::replace(output.begin(), output.end(), '\n', ' ');
      throw InputError("sbatch", "", WIFEXITED(status) && WEXITSTATUS(status) == 127
                                         ? "not found: is Slurm installed here? (--dry-run prints the script)"
                                         : "refused the job: " + output);
    }
    const std::string job = output.substr(output.find_last_of('\n') == std::string::npos ? 0 : output.find_last_of('\n') + 1);
    std::cout << fmt::format("submitted job {} ({} of {} shards; script {}); `rummage bench status {}` shows progress\n",
                             job, left.size(), a.options.shards, script_path, a.dir);
  });

  CLI::App* status = bench->add_subcommand("status", "Progress of a sharded run's shards: done, running, missing");
  auto status_args = std::make_shared<MergeArgs>();
  status->add_option("results", status_args->dir, "Results directory given to every shard's bench run")->required();
  status->add_flag("--json", status_args->json, "Print JSON");
  status->callback([status_args] {
    nlohmann::json out = nlohmann::json::array();
    for (const ShardProgress& p : ShardStatus(status_args->dir)) {
      out.push_back({{"shard", p.index}, {"done", p.done}, {"total", p.total}, {"state", ShardStateName(p.state)}});
    }
    if (status_args->json) {
      WriteJson(out, "-");
      return;
    }
    for (const auto& p : out) {
      std::cout << fmt::format("shard {:>4}: {:<8} {}/{}\n", p["shard"].get<int>(), p["state"].get<std::string>(),
                               p["done"].get<size_t>(), p["total"].get<size_t>());
    }
  });

  RegisterBenchAuditCommand(*bench);

  CLI::App* report = bench->add_subcommand("report", "Tables and plots from a results directory");
  struct ReportArgs {
    ReportOptions options;
    std::string other;
    bool json = false, no_plots = false;
  };
  auto report_args = std::make_shared<ReportArgs>();
  report->add_option("results", report_args->options.dir, "Results directory of `bench run`")->required();
  report->add_option("other", report_args->other,
                     "A second results directory: report it too and compare the two, if they ran the same trials "
                     "(exit 3 when they did not)");
  report->add_flag("--no-plots", report_args->no_plots, "Write the table only");
  report->add_flag("--json", report_args->json, "Print the summary as JSON");
  report->callback([report_args] {
    report_args->options.plots = !report_args->no_plots;
    const nlohmann::json summary = WriteReport(report_args->options);
    if (!report_args->other.empty()) {
      ReportOptions other = report_args->options;
      other.dir = report_args->other;
      const ResultsComparison comparison =
          CompareResults(report_args->options.dir, summary, other.dir, WriteReport(other));
      if (report_args->json) {
        WriteJson(comparison.json, "-");
      } else if (comparison.comparable) {
        std::cout << comparison.Markdown();
      }
      if (!comparison.comparable) throw CommandFault(comparison.reason);
      return;
    }
    if (report_args->json) {
      WriteJson(summary, "-");
      return;
    }
    // Columns as wide as their longest label (a label longer than a fixed width pushed its row out of line).
    size_t target_width = 6, policy_width = 6;
    for (const auto& row : summary["rows"]) {
      target_width = std::max(target_width, row["target"].get<std::string>().size());
      policy_width = std::max(policy_width, row["policy_label"].get<std::string>().size());
    }
    // A moving robot's suite leads with the seconds it took to find the target (median, and regret to the oracle).
    const bool seconds = !summary["rows"].empty() && summary["rows"][0].contains("seconds_median");
    const auto signed_or_dash = [](const nlohmann::json& row, const char* key) {
      return row["regret_to"].is_null() ? std::string("-")
             : row[key].is_null()       ? std::string("never")
                                        : fmt::format("{:+.2f}", row[key].get<double>());
    };
    std::cout << fmt::format("{:<{}} {:<{}} {:>6} {:>7} ", "target", target_width, "policy", policy_width, "trials",
                             "found%");
    if (seconds) std::cout << fmt::format("{:>9} {:>9} ", "median s", "regret s");
    std::cout << fmt::format("{:>7} {:>7} {:>7} {:>9} {:>7} {:>8} {:>8}  {}\n", "mean", "regret", "median", "IQR", "p90",
                             "ECE", "ECE|some", "how they ended");
    auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("never") : fmt::format("{:.1f}", v.get<double>()); };
    for (const auto& row : summary["rows"]) {
      std::string ended;
      for (const auto& [name, n] : row["outcomes"]["statuses"].items()) {
        ended += (ended.empty() ? "" : ", ") + fmt::format("{} {}", n.get<int>(), name);
      }
      // The regret is "-" without an oracle in the suite, "never" when the policy missed a target the oracle found.
      const std::string regret = signed_or_dash(row, "regret");
      std::cout << fmt::format("{:<{}} {:<{}} {:>6} {:>6.1f}% ", row["target"].get<std::string>(), target_width,
                               row["policy_label"].get<std::string>(), policy_width, row["trials"].get<size_t>(),
                               100.0 * row["found_fraction"].get<double>());
      if (seconds) std::cout << fmt::format("{:>9} {:>9} ", show(row["seconds_median"]), signed_or_dash(row, "seconds_regret"));
      std::cout << fmt::format("{:>7} {:>7} {:>7} {:>4}-{:<4} {:>7} {:>8} {:>8}  {}\n",
                               row["mean"].is_null() ? "never" : fmt::format("{:.2f}", row["mean"].get<double>()), regret,
                               show(row["median"]), show(row["q25"]), show(row["q75"]), show(row["p90"]),
                               row["ece"].is_null() ? "-" : fmt::format("{:.3f}", row["ece"].get<double>()),
                               row["ece_task"].is_null() ? "-" : fmt::format("{:.3f}", row["ece_task"].get<double>()),
                               ended);
    }
    std::cout << "wrote " << report_args->options.dir << "/report.md and summary.json"
              << (report_args->options.plots ? " and the figures" : "") << "\n";
  });
}

void RegisterPoliciesCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("policies", "List search policies and their parameters");
  struct Args {
    std::vector<std::string> plugins;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--plugin", args->plugins, "Policy plugin shared library (repeatable)");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] {
    const PolicyRegistry registry = MakeRegistry(args->plugins);
    nlohmann::json out = nlohmann::json::array();
    for (const PolicyInfo& info : registry.policies()) {
      nlohmann::json params = nlohmann::json::array();
      for (const ParamSpec& p : info.params) {
        const char* type = p.type == ParamSpec::Type::kInt ? "int" : p.type == ParamSpec::Type::kBool ? "bool" : "double";
        params.push_back({{"name", p.name}, {"type", type}, {"default", p.default_value}, {"min", p.min},
                          {"max", p.max}, {"doc", p.doc}});
      }
      out.push_back({{"name", info.name}, {"description", info.description}, {"params", params}});
    }
    if (args->json) {
      WriteJson(out, "-");
      return;
    }
    for (const auto& p : out) {
      std::cout << p["name"].get<std::string>() << ": " << p["description"].get<std::string>() << "\n";
      for (const auto& param : p["params"]) {
        std::cout << fmt::format("    {} ({}, default {}, range [{}, {}]): {}\n", param["name"].get<std::string>(),
                                 param["type"].get<std::string>(), param["default"].get<double>(),
                                 param["min"].get<double>(), param["max"].get<double>(), param["doc"].get<std::string>());
      }
    }
  });
}

}  // namespace rummage::cli
