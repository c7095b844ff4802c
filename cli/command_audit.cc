// rummage bench audit SUITE --trials 0-59 [-o audit.json] [--plugin LIB]...
//   runs a suite's trials exactly as `bench run` does, with the belief audited against the truth at every decision
//   (benchmark/runner/belief_audit.h), and prints per target and policy how often the belief rules out where a
//   hidden target really is.
#include <fmt/format.h>

#include <iostream>
#include <map>

#include "benchmark/runner/belief_audit.h"
#include "benchmark/runner/progress_bar.h"
#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "benchmark/runner/trial_selection.h"
#include "cli/command_common.h"
#include "cli/commands.h"
#include "cli/registries.h"

namespace rummage::cli {
namespace {

struct AuditArgs {
  std::string suite, trials = "0-29", output;
  std::vector<std::string> plugins;
};

struct Tally {
  size_t cases = 0, ruled_out = 0, mostly_known = 0, p_below = 0;  // cases: decisions x hidden target objects
  double free = 0, occupied = 0;
  size_t blocked = 0, blocked_by_free = 0;  // some footprint column short of the height; the first such by a free cell
  // Of the P < 0.01 cases, those whose footprint is unknown up to the template's height and whose template fits the
  // empty space: the map allows the true place, so the composition posterior (not the packing) rules it out.
  size_t p_below_map_clear = 0;
  size_t p_given_some_below = 0;  // P(target in c | some container hides one) < 0.01
  size_t trials = 0, trials_p_below = 0;  // trials with a case; those with a P < 0.01 case
};

void RunAudit(const AuditArgs& args) {
  const PolicyRegistry registry = MakeRegistry(args.plugins);
  const Suite suite = LoadSuite(args.suite, registry, MakeWorldRegistry());
  const TrialSelection selection = TrialSelection::Parse(args.trials, suite.num_trials(), "--trials");
  const SuiteSetup setup(suite, registry);
  std::map<std::pair<std::string, std::string>, Tally> tallies;  // (target, policy label)
  nlohmann::json trials = nlohmann::json::array();
  size_t selected = 0;
  for (size_t index = 0; index < suite.num_trials(); ++index) selected += selection.Contains(index);
  ProgressBar progress(suite.name + " audit", selected, 0);
  TrialWorldCache cache;
  for (size_t index = 0; index < suite.num_trials(); ++index) {
    if (!selection.Contains(index)) continue;
    const TrialKey key = TrialKey::FromIndex(suite, index);
    std::unique_ptr<BeliefAudit> audit;
    const TrialObserverFactory observe = [&](const TrialKey&, World&, const Domain& domain) {
      audit = std::make_unique<BeliefAudit>(domain, domain.target_type);
      return std::unique_ptr<EpisodeObserver>(new ObserverList({audit.get()}));
    };
    const TrialRecord record = RunTrial(setup, key, observe, &cache);
    Tally& tally = tallies[{record.target, record.policy_label}];
    const size_t cases_before = tally.cases, p_below_before = tally.p_below;
    for (const AuditedDecision& d : audit->decisions()) {
      for (const HiddenTargetCells& t : d.targets) {
        const double all = static_cast<double>(t.unknown + t.free + t.occupied);
        ++tally.cases;
        tally.ruled_out += t.unknown == 0;
        tally.mostly_known += t.KnownFraction() > 0.5;
        tally.p_below += t.p_target < 0.01;
        tally.free += all > 0 ? static_cast<double>(t.free) / all : 0.0;
        tally.occupied += all > 0 ? static_cast<double>(t.occupied) / all : 0.0;
        tally.blocked += t.short_by_free + t.short_by_occupied > 0;
        tally.blocked_by_free += t.short_by_free > 0;
        tally.p_below_map_clear += t.p_target < 0.01 && t.short_by_free + t.short_by_occupied == 0 && t.template_fits;
        tally.p_given_some_below += t.p_given_some < 0.01;
      }
    }
    tally.trials += tally.cases > cases_before;
    tally.trials_p_below += tally.p_below > p_below_before;
    trials.push_back({{"trial", index}, {"domain", record.domain}, {"policy", record.policy_label},
                      {"target", record.target}, {"items_moved", record.items_moved()}, {"decisions", audit->ToJson()}});
    progress.Advance();
  }
  progress.Finish();
  nlohmann::json summary = nlohmann::json::array();
  std::cout << fmt::format("{:<8} {:<14} {:>7} {:>9} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9} {:>9} {:>10} {:>9}\n",
                           "target", "policy", "cases", "P<0.01", "known>50%", "no cell", "free", "occupied",
                           "blocked", "by free", "map clear", "P|some<.01", "trials");
  for (const auto& [group, t] : tallies) {
    const double n = t.cases ? static_cast<double>(t.cases) : 1.0;
    std::cout << fmt::format(
        "{:<8} {:<14} {:>7} {:>8.1f}% {:>8.1f}% {:>8.1f}% {:>7.1f}% {:>7.1f}% {:>8.1f}% {:>8.1f}% {:>8.1f}% {:>9.1f}% {:>9}\n",
        group.first, group.second, t.cases, 100.0 * t.p_below / n, 100.0 * t.mostly_known / n, 100.0 * t.ruled_out / n,
        100.0 * t.free / n, 100.0 * t.occupied / n, 100.0 * t.blocked / n, 100.0 * t.blocked_by_free / n,
        100.0 * t.p_below_map_clear / n, 100.0 * t.p_given_some_below / n,
        fmt::format("{}/{}", t.trials_p_below, t.trials));
    summary.push_back({{"target", group.first}, {"policy", group.second}, {"cases", t.cases},
                       {"p_below_0_01", t.p_below}, {"mostly_known", t.mostly_known}, {"no_unknown_cell", t.ruled_out},
                       {"mean_free_fraction", t.free / n}, {"mean_occupied_fraction", t.occupied / n},
                       {"footprint_blocked", t.blocked}, {"footprint_blocked_by_free", t.blocked_by_free},
                       {"p_below_0_01_map_clear", t.p_below_map_clear}, {"p_given_some_below_0_01", t.p_given_some_below},
                       {"trials", t.trials}, {"trials_p_below_0_01", t.trials_p_below}});
  }
  std::cout << "cases: decisions x target objects still hidden; P<0.01: the policy's P(target in its container); "
               "known>50%: most cells of its true box known (free or occupied); no cell: none unknown; free, "
               "occupied: mean share of its cells; blocked: some column of its footprint has a known cell below its height (the "
               "packer cannot put it where it is); by free: such a cell is free; map clear: P<0.01 though the footprint is "
               "unknown up to its height and the template fits (the composition posterior rules it out, not the map); "
               "P|some<.01: P(target in its container | some container hides one) below 0.01; trials: trials with a "
               "P<0.01 case / trials with a case\n";
  if (!args.output.empty()) WriteJson({{"suite", suite.name}, {"summary", summary}, {"trials", trials}}, args.output);
}

}  // namespace

void RegisterBenchAuditCommand(CLI::App& bench) {
  CLI::App* cmd = bench.add_subcommand(
      "audit", "Run trials with the belief checked against the truth at every decision: where a hidden target is");
  auto args = std::make_shared<AuditArgs>();
  cmd->add_option("suite", args->suite, "Suite file, or a shipped suite's name (e.g. paper-fig4)")->required();
  cmd->add_option("--trials", args->trials, "Trials to run (e.g. 0-29,40 or all)")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Also write every decision's audit as JSON");
  cmd->add_option("--plugin", args->plugins, "Policy plugin shared library (repeatable)");
  cmd->callback([args] { RunAudit(*args); });
}

}  // namespace rummage::cli
