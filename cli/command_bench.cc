// rummage bench run SUITE -o DIR [--threads N] [--plugin LIB]... [--video TRIALS]   and   rummage bench report DIR
#include <fmt/format.h>

#include <iostream>

#include "benchmark/runner/report.h"
#include "benchmark/runner/shards.h"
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
#include "env/shelf_sim/shelf_world.h"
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
    std::vector<std::string> plugins;
    std::string video, shard;
    VideoArgs video_args;
    bool json = false, no_progress = false;
  };
  auto run_args = std::make_shared<RunArgs>();
  run->add_option("suite", run_args->suite, "Suite file, e.g. benchmark/suites/paper-fig4.json")->required();
  run->add_option("-o,--output", run_args->options.output_dir, "Results directory (resumed if it exists)")->required();
  run->add_option("--threads", run_args->options.threads, "Worker threads (0 = all cores)")->capture_default_str();
  run->add_option("--plugin", run_args->plugins, "Policy plugin shared library (repeatable)");
  run->add_option("--stop-after", run_args->options.stop_after, "Stop after this many new trials (0 = all)");
  run->add_flag("--no-progress", run_args->no_progress, "No progress bar");
  run->add_flag("--json", run_args->json, "Print a JSON summary");
  CLI::Option* video = run->add_option(
      "--video", run_args->video, "Record these trials (e.g. 0-3,17 or all) to DIR/videos/<trial>-<policy>-<target>-<status>.mp4");
  run_args->video_args.AddTo(run, video);
  run->add_option("--shard", run_args->shard,
                  "Run only shard K of N (K/N, from 0) into DIR/shard-K-of-N; `bench merge DIR` joins the shards");
  run->callback([run_args, video] {
    const PolicyRegistry registry = MakeRegistry(run_args->plugins);
    const Suite suite = LoadSuite(run_args->suite, registry, MakeWorldRegistry());  // validated before any write
    run_args->options.progress = !run_args->no_progress;
    std::string error;
    if (!run_args->options.IsValid(&error)) throw InputError("--threads", "", error);
    if (!run_args->shard.empty()) run_args->options.shard = ShardSpec::Parse(run_args->shard, "--shard");
    if (video->count() > 0) {  // given, even empty: an empty list is refused, not ignored
      run_args->options.observe =
          MakeTrialVideos(suite, TrialSelection::Parse(run_args->video, suite.num_trials(), "--video"),
                          run_args->video_args.Options(), run_args->options.output_dir);
    }
    const RunSummary summary = RunSuite(suite, registry, run_args->options);
    const size_t done = summary.already_done + summary.ran;
    if (run_args->json) {
      WriteJson({{"suite", suite.name}, {"output", run_args->options.output_dir}, {"total", summary.total},
                 {"already_done", summary.already_done}, {"ran", summary.ran}, {"interrupted", summary.interrupted},
                 {"seconds", summary.seconds}},
                "-");
    } else {
      std::cout << fmt::format("{}: {} of {} trials done ({} new in {:.1f} s) -> {}\n", suite.name, done,
                               summary.total, summary.ran, summary.seconds, run_args->options.output_dir);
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

  CLI::App* report = bench->add_subcommand("report", "Tables and plots from a results directory");
  struct ReportArgs {
    ReportOptions options;
    bool json = false, no_plots = false;
  };
  auto report_args = std::make_shared<ReportArgs>();
  report->add_option("results", report_args->options.dir, "Results directory of `bench run`")->required();
  report->add_flag("--no-plots", report_args->no_plots, "Write the table only");
  report->add_flag("--json", report_args->json, "Print the summary as JSON");
  report->callback([report_args] {
    report_args->options.plots = !report_args->no_plots;
    const nlohmann::json summary = WriteReport(report_args->options);
    if (report_args->json) {
      WriteJson(summary, "-");
      return;
    }
    std::cout << fmt::format("{:<10} {:<16} {:>6} {:>7} {:>7} {:>9} {:>7} {:>8}\n", "target", "policy", "trials",
                             "found%", "median", "IQR", "p90", "ECE");
    auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("never") : fmt::format("{:.1f}", v.get<double>()); };
    for (const auto& row : summary["rows"]) {
      std::cout << fmt::format("{:<10} {:<16} {:>6} {:>6.1f}% {:>7} {:>4}-{:<4} {:>7} {:>8}\n",
                               row["target"].get<std::string>(), row["policy_label"].get<std::string>(),
                               row["trials"].get<size_t>(), 100.0 * row["found_fraction"].get<double>(),
                               show(row["median"]), show(row["q25"]), show(row["q75"]), show(row["p90"]),
                               row["ece"].is_null() ? "-" : fmt::format("{:.3f}", row["ece"].get<double>()));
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
