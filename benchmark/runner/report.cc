#include "benchmark/runner/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "benchmark/plots/python_plot.h"
#include "benchmark/runner/bootstrap.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "benchmark/runner/results_store.h"
#include "benchmark/runner/trial_record.h"

extern const char* const kBenchReportPlotScript;

namespace rummage {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Bootstrap resamples for the intervals (a report of 6000 trials takes well under a second with them).
constexpr int kResamples = 2000;
constexpr uint64_t kBootstrapSeed = 2013;

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::string Show(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "never"; }

struct Group {
  std::vector<double> moved;  // infinity = not found
  std::map<int, double> moved_by_domain;
  double containers = 0, cost = 0, planning_ms = 0;
  size_t decisions = 0, found = 0;
  std::vector<double> p;
  std::vector<int> truth;
  // Worlds whose robot moves (pr2-arm removals): seconds moved per trial, arm planning, removals done, and the arm's
  // refusals by kind.
  std::vector<double> motion_s;
  double arm_planning_s = 0;
  size_t removals = 0;
  std::map<std::string, int> arm_failures;
  int arm_refused_objects = 0;
};

// The refusals that are the arm's failing to take an object out, as records spell them (RefusalName, env/world.h).
bool ArmFailure(const std::string& kind) {
  for (const Refusal arm : kArmFailures) {
    if (kind == RefusalName(arm)) return true;
  }
  return false;
}

}  // namespace

std::string FileLabel(const std::string& label) {
  std::string out = label;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
  }
  return out;
}

double ExpectedCalibrationError(const std::vector<double>& predicted, const std::vector<int>& truth) {
  constexpr int kBins = 10;
  std::vector<double> sum_p(kBins, 0.0), sum_y(kBins, 0.0), count(kBins, 0.0);
  for (size_t i = 0; i < predicted.size(); ++i) {
    const int b = std::clamp(static_cast<int>(predicted[i] * kBins), 0, kBins - 1);
    sum_p[static_cast<size_t>(b)] += predicted[i];
    sum_y[static_cast<size_t>(b)] += truth[i];
    count[static_cast<size_t>(b)] += 1.0;
  }
  double ece = 0.0;
  for (int b = 0; b < kBins; ++b) {
    const size_t i = static_cast<size_t>(b);
    if (count[i] > 0) ece += count[i] / static_cast<double>(predicted.size()) * std::abs(sum_p[i] / count[i] - sum_y[i] / count[i]);
  }
  return ece;
}

nlohmann::json WriteReport(const ReportOptions& options) {
  const std::string context_path = ResultsStore::ContextPath(options.dir);
  const std::string trials_path = ResultsStore::TrialsPath(options.dir);
  const nlohmann::json context = ReadJsonFile(context_path);
  const JsonField context_root(context, context_path);
  const JsonField suite = context_root["suite"];
  const std::string suite_name = suite["name"].AsString();
  const std::string suite_hash = context_root["suite_hash"].AsString();
  const size_t trials_total = static_cast<size_t>(context_root["trials_total"].AsNonNegativeInt());
  // The suite's targets and policies in its order, with the labels the runner gave them (a label defaults to the
  // name, as the suite parser says).
  struct Entry {
    std::string name, label;
  };
  const auto entries = [](const JsonField& list, const char* name_key) {
    list.ExpectArray();
    std::vector<Entry> out;
    for (size_t i = 0; i < list.Size(); ++i) {
      const std::string name = list[i][name_key].AsString();
      out.push_back({name, list[i].Has("label") ? list[i]["label"].AsString() : name});
    }
    return out;
  };
  const std::vector<Entry> targets = entries(suite["targets"], "type"), policies = entries(suite["policies"], "name");
  std::vector<std::string> tags;
  if (suite.Has("tags")) {
    for (size_t i = 0; i < suite["tags"].Size(); ++i) tags.push_back(suite["tags"][i].AsString());
  }

  std::error_code missing;
  if (!std::filesystem::exists(trials_path, missing)) throw InputError(trials_path, "", "cannot open trial records");
  std::map<std::pair<std::string, std::string>, Group> groups;  // (target, policy label)
  size_t trials = 0;
  bool moving_robot = false;
  const TrialRecordsFile file = ReadTrialRecords(trials_path, trials_total);
  for (size_t i = 0; i < file.records.size(); ++i) {
    const TrialRecord& record = file.records[i];
    const std::string where = "line " + std::to_string(file.lines[i]);
    const auto known = [](const std::vector<Entry>& list, const std::string& name, const std::string& label) {
      return std::any_of(list.begin(), list.end(), [&](const Entry& e) { return e.name == name && e.label == label; });
    };
    if (!known(targets, record.target, record.target_label) || !known(policies, record.policy, record.policy_label)) {
      throw InputError(trials_path, where, "a record of a policy or target this suite does not have");
    }
    Group& g = groups[{record.target, record.policy_label}];
    g.moved.push_back(record.found() ? record.items_moved() : kNever);
    g.moved_by_domain[record.domain] = g.moved.back();
    g.found += record.found() ? 1 : 0;
    g.containers += record.containers_visited();
    g.cost += record.cost;
    g.decisions += static_cast<size_t>(record.decisions);
    g.planning_ms += record.planning_ms_total();
    g.p.insert(g.p.end(), record.calibration_p.begin(), record.calibration_p.end());
    g.truth.insert(g.truth.end(), record.calibration_in.begin(), record.calibration_in.end());
    g.motion_s.push_back(record.motion_s);
    g.arm_planning_s += record.arm_planning_s;
    g.removals += record.removals.size();
    g.arm_refused_objects += record.arm_refused_objects;
    for (const auto& [kind, count] : record.refusals_by_kind) {
      if (ArmFailure(kind)) g.arm_failures[kind] += count;
    }
    moving_robot |= record.motion_s > 0.0;
    ++trials;
  }
  if (trials == 0) throw InputError(trials_path, "", "no trial records yet: run `rummage bench run` first");

  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "| target | policy | trials | found | median | 95% CI | IQR | 90th pct | containers visited | ms / decision | ECE |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string motion_table =
      "| target | policy | motion s / trial (median) | IQR | arm planning s / trial | removals done | arm refusals | "
      "removal success | objects left by the arm | object success | refusals by kind |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  uint64_t bootstrap_seed = kBootstrapSeed;
  for (const Entry& target : targets) {
    for (const Entry& policy : policies) {
      const std::string& target_name = target.name;
      const std::string& policy_name = policy.name;
      const auto it = groups.find({target_name, policy.label});
      if (it == groups.end()) continue;
      Group& g = it->second;
      std::sort(g.moved.begin(), g.moved.end());
      const double n = static_cast<double>(g.moved.size());
      const double median = SortedPercentile(g.moved, 50), q25 = SortedPercentile(g.moved, 25),
                   q75 = SortedPercentile(g.moved, 75), p90 = SortedPercentile(g.moved, 90);
      const Interval median_ci = BootstrapMedian(g.moved, kResamples, bootstrap_seed++);
      const double ms = g.decisions ? g.planning_ms / static_cast<double>(g.decisions) : 0.0;
      const bool calibrated = !g.p.empty();
      const double ece = calibrated ? ExpectedCalibrationError(g.p, g.truth) : 0.0;
      const std::string& label = policy.label;
      rows.push_back({{"target", target_name},
                      {"target_label", target.label},
                      {"policy", policy_name},
                      {"policy_label", label},
                      {"trials", g.moved.size()},
                      {"found_fraction", static_cast<double>(g.found) / n},
                      {"median", Finite(median)},
                      {"median_ci95", {Finite(median_ci.low), Finite(median_ci.high)}},
                      {"q25", Finite(q25)},
                      {"q75", Finite(q75)},
                      {"p90", Finite(p90)},
                      {"mean_containers_visited", g.containers / n},
                      {"mean_cost", g.cost / n},
                      {"ms_per_decision", ms},
                      {"ece", calibrated ? nlohmann::json(ece) : nlohmann::json(nullptr)},
                      {"calibration_pairs", g.p.size()}});
      table += fmt::format("| {} ({}) | {} | {} | {:.1f}% | {} | {}–{} | {}–{} | {} | {:.2f} | {:.2f} | {} |\n",
                           target_name, target.label, label, g.moved.size(),
                           100.0 * static_cast<double>(g.found) / n, Show(median), Show(median_ci.low),
                           Show(median_ci.high), Show(q25), Show(q75), Show(p90),
                           g.containers / n, ms, calibrated ? fmt::format("{:.3f}", ece) : "–");
      if (!moving_robot) continue;
      std::sort(g.motion_s.begin(), g.motion_s.end());
      int failures = 0;
      std::string kinds;
      for (const auto& [kind, count] : g.arm_failures) {
        failures += count;
        kinds += (kinds.empty() ? "" : ", ") + fmt::format("{} {}", kind, count);
      }
      const double attempts = static_cast<double>(g.removals) + failures;
      const double success = attempts > 0 ? static_cast<double>(g.removals) / attempts : 1.0;
      // Objects rather than attempts: a refused object is asked for again after the next removal.
      const double objects = static_cast<double>(g.removals) + g.arm_refused_objects;
      const double object_success = objects > 0 ? static_cast<double>(g.removals) / objects : 1.0;
      rows.back()["median_motion_s"] = SortedPercentile(g.motion_s, 50);
      rows.back()["mean_arm_planning_s"] = g.arm_planning_s / n;
      rows.back()["removals"] = g.removals;
      rows.back()["arm_refusals"] = g.arm_failures;
      rows.back()["removal_success"] = success;
      rows.back()["arm_refused_objects"] = g.arm_refused_objects;
      rows.back()["object_success"] = object_success;
      motion_table += fmt::format("| {} ({}) | {} | {:.1f} | {:.1f}–{:.1f} | {:.2f} | {} | {} | {:.1f}% | {} | {:.1f}% | {} |\n",
                                  target_name, target.label, label, SortedPercentile(g.motion_s, 50),
                                  SortedPercentile(g.motion_s, 25), SortedPercentile(g.motion_s, 75),
                                  g.arm_planning_s / n, g.removals, failures, 100.0 * success,
                                  g.arm_refused_objects, 100.0 * object_success, kinds.empty() ? "–" : kinds);
    }
  }
  // Orderings: every pair of the suite's policies on the domains both ran, per target.
  nlohmann::json comparisons = nlohmann::json::array();
  std::string orderings =
      "| target | A | B | domains | A fewer | B fewer | margin (A fewer − B fewer), 95% CI | verdict |\n"
      "|---|---|---|---:|---:|---:|---:|---|\n";
  for (const Entry& target : targets) {
    for (size_t i = 0; i < policies.size(); ++i) {
      for (size_t j = i + 1; j < policies.size(); ++j) {
        const auto a = groups.find({target.name, policies[i].label}), b = groups.find({target.name, policies[j].label});
        if (a == groups.end() || b == groups.end()) continue;
        std::vector<double> moved_a, moved_b;
        for (const auto& [domain, moved] : a->second.moved_by_domain) {
          const auto other = b->second.moved_by_domain.find(domain);
          if (other == b->second.moved_by_domain.end()) continue;
          moved_a.push_back(moved);
          moved_b.push_back(other->second);
        }
        if (moved_a.empty()) continue;
        const PairedComparison c = ComparePaired(moved_a, moved_b, kResamples, bootstrap_seed++);
        const std::string verdict = c.margin.low > 0.0  ? policies[i].label + " fewer"
                                    : c.margin.high < 0.0 ? policies[j].label + " fewer"
                                                          : "not separated";
        comparisons.push_back({{"target", target.name},
                               {"a", policies[i].label},
                               {"b", policies[j].label},
                               {"domains", c.domains},
                               {"a_fewer", c.a_fewer},
                               {"b_fewer", c.b_fewer},
                               {"margin_ci95", {c.margin.low, c.margin.high}},
                               {"verdict", verdict}});
        orderings += fmt::format("| {} ({}) | {} | {} | {} | {:.1f}% | {:.1f}% | {:+.3f} to {:+.3f} | {} |\n",
                                 target.name, target.label, policies[i].label, policies[j].label, c.domains,
                                 100.0 * c.a_fewer, 100.0 * c.b_fewer, c.margin.low, c.margin.high, verdict);
      }
    }
  }
  const nlohmann::json summary = {{"suite", suite_name}, {"suite_hash", suite_hash}, {"trials", trials},
                                  {"rows", rows}, {"comparisons", comparisons}};
  std::string report = fmt::format("# {} — {} trials\n\nItems moved until the target was seen (lower is better). "
                                   "Trials that never found it count as never (a percentile they reach reads "
                                   "\"never\").\n\n",
                                   suite_name, trials);
  report += table;
  if (std::find(tags.begin(), tags.end(), "paper-fig4") != tags.end()) {
    report += "\nPaper (Wong et al. 2013, Fig. 4a): Systematic, small target: median 12, 90% of trials within 20.\n";
  }
  report += fmt::format("\n95% CI: percentile bootstrap of the median over the policy's trials ({} resamples).\n",
                        kResamples);
  report += "\nECE: expected calibration error of the policy's P(target in container) over all decisions and "
            "containers (10 bins); see reliability.png.\n";
  if (moving_robot) {
    report += "\n## Robot motion\n\nSeconds the robot moved per trial (arm motions as executed, drives and the "
              "carry as charged; the world's cost), wall-clock seconds of arm planning per trial, and the removals "
              "the arm did against those it was asked for and refused (no_ik, no_path, dropped, arm_collision). A "
              "refused removal is often asked for again after the next one, so the removal success counts attempts; "
              "the object success counts objects: removals done against those plus the objects the arm refused and "
              "never took out.\n\n";
    report += motion_table;
  }
  if (!comparisons.empty()) {
    report += fmt::format("\n## Orderings\n\nEach pair of policies on the domains both ran: the share of domains "
                          "where each moved fewer items (never found counts as more than any number; ties are "
                          "neither), and a bootstrap interval over domains ({} resamples) of the difference. The "
                          "verdict names the policy that moves fewer when the interval excludes 0.\n\n",
                          kResamples);
    report += orderings;
  }
  WriteFileAtomically(options.dir + "/summary.json", summary.dump(2) + "\n");
  if (options.plots) {
    report += "\n";
    for (const Entry& target : targets) {
      report += fmt::format("![{0}](fig4_{0}.png) ", FileLabel(target.label));
    }
    report += "\n\n![footprint](fig5_footprint.png) ![reliability](reliability.png)\n";
    RunPythonScript("bench_report.py", kBenchReportPlotScript, {trials_path, context_path, options.dir});
  }
  WriteFileAtomically(options.dir + "/report.md", report);
  return summary;
}

}  // namespace rummage
