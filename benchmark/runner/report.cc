#include "benchmark/runner/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "benchmark/plots/python_plot.h"
#include "benchmark/runner/bootstrap.h"
#include "benchmark/runner/calibration.h"
#include "benchmark/runner/learning_curve.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/task_id.h"
#include "core/json_io.h"
#include "benchmark/runner/results_store.h"
#include "benchmark/runner/trial_outcomes.h"
#include "benchmark/runner/trial_record.h"

extern const char* const kBenchReportPlotScript;

namespace rummage {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Bootstrap resamples for the intervals (a report of 6000 trials takes well under a second with them).
constexpr int kResamples = 2000;
constexpr uint64_t kBootstrapSeed = 2013;
// The cost intervals' seeds, apart from the medians' and the orderings' so that adding them changed neither; the
// means' and regrets' likewise.
constexpr uint64_t kCostBootstrapSeed = 20130;
constexpr uint64_t kMeanBootstrapSeed = 201300;
constexpr uint64_t kSecondsBootstrapSeed = 7201300;

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::string Show(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "never"; }

struct Group {
  std::vector<double> moved;  // infinity = not found
  std::vector<double> costs;  // the world's cost per trial (items, volume or seconds)
  std::map<int, double> moved_by_domain;
  std::map<int, double> cost_by_domain;  // infinity = not found
  TrialOutcomes outcomes;
  double containers = 0, cost = 0, planning_ms = 0;
  size_t decisions = 0, found = 0;
  std::vector<double> p, p_one, p_task;
  std::vector<int> truth;
  // Worlds whose robot moves (pr2-arm removals): seconds moved per trial, arm planning, removals done, and the arm's
  // refusals by kind.
  std::vector<double> motion_s;
  // Seconds the robot moved until it saw the target (infinity = not found): a moving robot's lead numbers.
  std::vector<double> seconds;
  std::map<int, double> seconds_by_domain;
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

namespace {

// A suite's target or policy entry, with the label the runner gave it (a label defaults to the name).
struct Entry {
  std::string name, label;
};

// A results directory read back: the suite's entries in its order, and the records grouped by (target, policy).
struct LoadedResults {
  std::string context_path, trials_path;
  std::string suite_name, suite_hash;
  std::string task_id, trials_hash, world_hash;  // "" in results written before they were recorded
  std::vector<Entry> targets, policies;
  std::vector<std::string> tags;
  nlohmann::json suite_json;  // the suite as the run read it
  std::map<std::pair<std::string, std::string>, Group> groups;  // (target, policy label)
  size_t trials = 0;
  bool moving_robot = false;  // a world whose robot moves (pr2-arm): the report adds its motion table
  bool cost_is_items = true;  // every trial cost what it moved (unit costs): no cost columns
  int sequences = 0, domains_per_sequence = 0;  // a learning suite's (context "learning"), else 0
};

LoadedResults LoadResults(const std::string& dir) {
  LoadedResults r;
  r.context_path = ResultsStore::ContextPath(dir);
  r.trials_path = ResultsStore::TrialsPath(dir);
  const nlohmann::json context = ReadJsonFile(r.context_path);
  const JsonField context_root(context, r.context_path);
  const JsonField suite = context_root["suite"];
  r.suite_name = suite["name"].AsString();
  r.suite_hash = context_root["suite_hash"].AsString();
  for (auto [key, field] : {std::pair{"task_id", &r.task_id}, {"trials_hash", &r.trials_hash}, {"world_hash", &r.world_hash}}) {
    if (context_root.Has(key)) *field = context_root[key].AsString();
  }
  const size_t trials_total = static_cast<size_t>(context_root["trials_total"].AsNonNegativeInt());
  if (context_root.Has("learning")) {
    r.sequences = context_root["learning"]["sequences"].AsNonNegativeInt32();
    r.domains_per_sequence = context_root["learning"]["domains_per_sequence"].AsNonNegativeInt32();
    if (r.sequences < 1 || r.domains_per_sequence < 1) context_root["learning"].Fail("expected at least 1 of each");
  }
  const auto entries = [](const JsonField& list, const char* name_key) {
    list.ExpectArray();
    std::vector<Entry> out;
    for (size_t i = 0; i < list.Size(); ++i) {
      const std::string name = list[i][name_key].AsString();
      out.push_back({name, list[i].Has("label") ? list[i]["label"].AsString() : name});
    }
    return out;
  };
  r.suite_json = suite.value();
  r.targets = entries(suite["targets"], "type");
  r.policies = entries(suite["policies"], "name");
  if (suite.Has("tags")) {
    for (size_t i = 0; i < suite["tags"].Size(); ++i) r.tags.push_back(suite["tags"][i].AsString());
  }

  std::error_code missing;
  if (!std::filesystem::exists(r.trials_path, missing)) throw InputError(r.trials_path, "", "cannot open trial records");
  const TrialRecordsFile file = ReadTrialRecords(r.trials_path, trials_total);
  for (size_t i = 0; i < file.records.size(); ++i) {
    const TrialRecord& record = file.records[i];
    const std::string where = "line " + std::to_string(file.lines[i]);
    const auto known = [](const std::vector<Entry>& list, const std::string& name, const std::string& label) {
      return std::any_of(list.begin(), list.end(), [&](const Entry& e) { return e.name == name && e.label == label; });
    };
    if (!known(r.targets, record.target, record.target_label) || !known(r.policies, record.policy, record.policy_label)) {
      throw InputError(r.trials_path, where, "a record of a policy or target this suite does not have");
    }
    Group& g = r.groups[{record.target, record.policy_label}];
    g.moved.push_back(record.found() ? record.items_moved() : kNever);
    g.moved_by_domain[record.domain] = g.moved.back();
    g.found += record.found() ? 1 : 0;
    g.containers += record.containers_visited();
    g.cost += record.episode.cost;
    g.costs.push_back(record.episode.cost);
    g.cost_by_domain[record.domain] = record.found() ? record.episode.cost : kNever;
    g.outcomes.Add(record);
    r.cost_is_items &= std::abs(record.episode.cost - record.items_moved()) < 1e-9;
    g.decisions += static_cast<size_t>(record.decisions());
    g.planning_ms += record.planning_ms_total();
    g.p.insert(g.p.end(), record.calibration_p.begin(), record.calibration_p.end());
    g.p_one.insert(g.p_one.end(), record.calibration_p_one.begin(), record.calibration_p_one.end());
    g.p_task.insert(g.p_task.end(), record.calibration_p_task.begin(), record.calibration_p_task.end());
    g.truth.insert(g.truth.end(), record.calibration_in.begin(), record.calibration_in.end());
    g.motion_s.push_back(record.episode.motion_s);
    g.seconds.push_back(record.found() ? record.episode.motion_s : kNever);
    g.seconds_by_domain[record.domain] = g.seconds.back();
    g.arm_planning_s += record.episode.arm_planning_s;
    g.removals += record.episode.removals.size();
    g.arm_refused_objects += record.episode.arm_refused_objects;
    for (const auto& [kind, count] : record.episode.refusals_by_kind) {
      if (ArmFailure(kind)) g.arm_failures[kind] += count;
    }
    r.moving_robot |= record.episode.motion_s > 0.0;
    ++r.trials;
  }
  if (r.trials == 0) throw InputError(r.trials_path, "", "no trial records yet: run `rummage bench run` first");
  return r;
}

// A mean and its percentile-bootstrap interval; infinite (never) when some value is, as a trial that never found
// the target costs more than any number; undefined without values.
struct MeanStats {
  size_t n = 0;
  double mean = 0;
  Interval ci;
  bool defined() const { return n > 0; }
};

MeanStats MeanWithInterval(const std::vector<double>& values, uint64_t seed) {
  MeanStats m;
  m.n = values.size();
  if (values.empty()) return m;
  if (std::any_of(values.begin(), values.end(), [](double v) { return !std::isfinite(v); })) {
    m.mean = kNever;
    m.ci = {kNever, kNever};
    return m;
  }
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  m.ci = BootstrapMean(values, kResamples, seed);
  return m;
}

// Per domain that both ran and where the reference found the target: a's value minus the reference's (infinite
// where a never found it). A domain where the reference failed says nothing about a's regret, so it is left out.
std::vector<double> PairedDifferences(const std::map<int, double>& a, const std::map<int, double>& reference) {
  std::vector<double> out;
  for (const auto& [domain, value] : a) {
    const auto other = reference.find(domain);
    if (other == reference.end() || !std::isfinite(other->second)) continue;
    out.push_back(std::isfinite(value) ? value - other->second : kNever);
  }
  return out;
}

// The suite's oracle (the first policy named "oracle"), against which regret is measured; nullptr without one.
const Entry* OracleOf(const LoadedResults& r) {
  for (const Entry& policy : r.policies) {
    if (policy.name == "oracle") return &policy;
  }
  return nullptr;
}

// One (target, policy) row of the report: its numbers, in summary.json's words.
struct RowStats {
  const Entry* target = nullptr;
  const Entry* policy = nullptr;
  size_t trials = 0, found = 0;
  double median = 0, q25 = 0, q75 = 0, p90 = 0;
  Interval median_ci, p90_ci;
  double mean_containers = 0, mean_cost = 0, ms_per_decision = 0;
  Interval mean_cost_ci, mean_motion_ci;
  double mean_motion_s = 0;
  const TrialOutcomes* outcomes = nullptr;
  // Items moved per trial (never found: infinite), and its regret to the oracle on the same domains (items; in the
  // world's cost too when costs are not items).
  MeanStats mean_moved, regret, cost_regret;
  const Entry* regret_to = nullptr;  // the oracle, when the suite ran one for this target
  // Of P(target in c) and of P(the one target is in c), over every decision and container.
  CalibrationStats calibration, calibration_one, calibration_task;
  // A moving robot's numbers.
  double motion_median = 0, motion_q25 = 0, motion_q75 = 0, mean_arm_planning_s = 0;
  size_t removals = 0;
  int arm_failures = 0, arm_refused_objects = 0;
  std::map<std::string, int> arm_failures_by_kind;
  double removal_success = 1, object_success = 1;
  // A moving robot's seconds to find the target, with their regret to the oracle (never where it was not found).
  double seconds_median = 0, seconds_p90 = 0;
  Interval seconds_median_ci, seconds_p90_ci;
  MeanStats seconds_mean, seconds_regret;
};

// The rows in the suite's order; the medians' bootstrap seeds are drawn from *bootstrap_seed in that order.
std::vector<RowStats> Aggregate(LoadedResults& r, uint64_t* bootstrap_seed) {
  std::vector<RowStats> rows;
  for (const Entry& target : r.targets) {
    const Entry* oracle = OracleOf(r);  // regret is measured against it where it ran this target
    if (oracle != nullptr && !r.groups.count({target.name, oracle->label})) oracle = nullptr;
    for (const Entry& policy : r.policies) {
      const auto it = r.groups.find({target.name, policy.label});
      if (it == r.groups.end()) continue;
      Group& g = it->second;
      std::sort(g.moved.begin(), g.moved.end());
      RowStats row;
      row.target = &target;
      row.policy = &policy;
      const double n = static_cast<double>(g.moved.size());
      row.trials = g.moved.size();
      row.found = g.found;
      row.median = SortedPercentile(g.moved, 50);
      row.q25 = SortedPercentile(g.moved, 25);
      row.q75 = SortedPercentile(g.moved, 75);
      row.p90 = SortedPercentile(g.moved, 90);
      row.median_ci = BootstrapMedian(g.moved, kResamples, (*bootstrap_seed)++);
      row.ms_per_decision = g.decisions ? g.planning_ms / static_cast<double>(g.decisions) : 0.0;
      row.calibration = Calibration(g.p, g.truth);
      row.calibration_one = Calibration(g.p_one, g.truth);
      row.calibration_task = Calibration(g.p_task, g.truth);
      const uint64_t mean_seed = kMeanBootstrapSeed + 3 * rows.size();
      row.mean_moved = MeanWithInterval(g.moved, mean_seed);
      row.p90_ci = BootstrapPercentile(g.moved, 90, kResamples, kMeanBootstrapSeed + 500000 + rows.size());
      row.regret_to = oracle;
      if (oracle != nullptr) {
        const Group& o = r.groups.at({target.name, oracle->label});
        row.regret = MeanWithInterval(PairedDifferences(g.moved_by_domain, o.moved_by_domain), mean_seed + 1);
        if (!r.cost_is_items) {
          row.cost_regret = MeanWithInterval(PairedDifferences(g.cost_by_domain, o.cost_by_domain), mean_seed + 2);
        }
      }
      row.mean_containers = g.containers / n;
      row.mean_cost = g.cost / n;
      row.outcomes = &g.outcomes;
      const uint64_t cost_seed = kCostBootstrapSeed + 2 * rows.size();
      row.mean_cost_ci = BootstrapMean(g.costs, kResamples, cost_seed);
      double motion = 0;
      for (double m : g.motion_s) motion += m;
      row.mean_motion_s = motion / n;
      row.mean_motion_ci = BootstrapMean(g.motion_s, kResamples, cost_seed + 1);
      if (r.moving_robot) {
        std::sort(g.motion_s.begin(), g.motion_s.end());
        row.motion_median = SortedPercentile(g.motion_s, 50);
        row.motion_q25 = SortedPercentile(g.motion_s, 25);
        row.motion_q75 = SortedPercentile(g.motion_s, 75);
        row.mean_arm_planning_s = g.arm_planning_s / n;
        row.removals = g.removals;
        row.arm_failures_by_kind = g.arm_failures;
        for (const auto& [kind, count] : g.arm_failures) row.arm_failures += count;
        const double attempts = static_cast<double>(g.removals) + row.arm_failures;
        row.removal_success = attempts > 0 ? static_cast<double>(g.removals) / attempts : 1.0;
        // Objects rather than attempts: a refused object is asked for again after the next removal.
        row.arm_refused_objects = g.arm_refused_objects;
        const double objects = static_cast<double>(g.removals) + g.arm_refused_objects;
        row.object_success = objects > 0 ? static_cast<double>(g.removals) / objects : 1.0;
        // Seeds of their own, so that adding these numbers left every other interval of the report as it was.
        const uint64_t seconds_seed = kSecondsBootstrapSeed + 4 * rows.size();
        std::sort(g.seconds.begin(), g.seconds.end());
        row.seconds_median = SortedPercentile(g.seconds, 50);
        row.seconds_p90 = SortedPercentile(g.seconds, 90);
        row.seconds_median_ci = BootstrapMedian(g.seconds, kResamples, seconds_seed);
        row.seconds_p90_ci = BootstrapPercentile(g.seconds, 90, kResamples, seconds_seed + 1);
        row.seconds_mean = MeanWithInterval(g.seconds, seconds_seed + 2);
        if (oracle != nullptr) {
          const Group& o = r.groups.at({target.name, oracle->label});
          row.seconds_regret = MeanWithInterval(PairedDifferences(g.seconds_by_domain, o.seconds_by_domain), seconds_seed + 3);
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

// A pair of policies over the domains both ran, from a value per domain (infinity: never found): the shares of
// domains where each is lower, the mean difference where neither ever missed, and the verdict.
struct PairedValues {
  PairedComparison c;
  MeanStats difference;  // mean over the domains of A's value minus B's; undefined if one never found the target
  std::string verdict;   // "<label> <lower>" where the interval excludes 0, else "not separated"
};

std::optional<PairedValues> ComparePair(const std::map<int, double>& a, const std::map<int, double>& b,
                                        const Entry& a_entry, const Entry& b_entry, const std::string& lower,
                                        uint64_t shares_seed, uint64_t mean_seed) {
  std::vector<double> values_a, values_b;
  for (const auto& [domain, value] : a) {
    const auto other = b.find(domain);
    if (other == b.end()) continue;
    values_a.push_back(value);
    values_b.push_back(other->second);
  }
  if (values_a.empty()) return std::nullopt;
  PairedValues pair{ComparePaired(values_a, values_b, kResamples, shares_seed), {}, ""};
  std::vector<double> difference;
  for (size_t d = 0; d < values_a.size(); ++d) difference.push_back(values_a[d] - values_b[d]);  // never: not finite
  const bool finite = std::all_of(difference.begin(), difference.end(), [](double v) { return std::isfinite(v); });
  if (finite) pair.difference = MeanWithInterval(difference, mean_seed);
  // By the mean difference's interval where every domain was found by both; by the shares otherwise.
  const Interval by = finite ? Interval{-pair.difference.ci.high, -pair.difference.ci.low} : pair.c.margin;
  pair.verdict = by.low > 0.0    ? a_entry.label + " " + lower
                 : by.high < 0.0 ? b_entry.label + " " + lower
                                 : "not separated";
  return pair;
}

// Every pair of the suite's policies on the domains both ran, per target: by items moved, and with a moving robot
// by its seconds too.
struct PairStats {
  const Entry* target;
  const Entry* a;
  const Entry* b;
  PairedValues items;
  std::optional<PairedValues> seconds;
};

std::vector<PairStats> Compare(const LoadedResults& r, uint64_t* bootstrap_seed) {
  std::vector<PairStats> pairs;
  for (const Entry& target : r.targets) {
    for (size_t i = 0; i < r.policies.size(); ++i) {
      for (size_t j = i + 1; j < r.policies.size(); ++j) {
        const auto a = r.groups.find({target.name, r.policies[i].label});
        const auto b = r.groups.find({target.name, r.policies[j].label});
        if (a == r.groups.end() || b == r.groups.end()) continue;
        const std::optional<PairedValues> items =
            ComparePair(a->second.moved_by_domain, b->second.moved_by_domain, r.policies[i], r.policies[j], "fewer",
                        *bootstrap_seed, kMeanBootstrapSeed + 1000000 + pairs.size());
        if (!items) continue;
        ++*bootstrap_seed;
        PairStats pair{&target, &r.policies[i], &r.policies[j], *items, std::nullopt};
        if (r.moving_robot) {
          pair.seconds = ComparePair(a->second.seconds_by_domain, b->second.seconds_by_domain, r.policies[i],
                                     r.policies[j], "sooner", kSecondsBootstrapSeed + 1000000 + 2 * pairs.size(),
                                     kSecondsBootstrapSeed + 1000001 + 2 * pairs.size());
        }
        pairs.push_back(std::move(pair));
      }
    }
  }
  return pairs;
}

// [low, high] of a mean's interval; null where it is undefined or never found.
nlohmann::json Interval95(const MeanStats& m) {
  if (!m.defined() || !std::isfinite(m.mean)) return nullptr;
  return {m.ci.low, m.ci.high};
}

nlohmann::json SummaryJson(const LoadedResults& r, const std::vector<RowStats>& rows,
                           const std::vector<PairStats>& pairs) {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const RowStats& row : rows) {
    nlohmann::json j = {{"target", row.target->name},
                        {"target_label", row.target->label},
                        {"policy", row.policy->name},
                        {"policy_label", row.policy->label},
                        {"trials", row.trials},
                        {"found_fraction", static_cast<double>(row.found) / static_cast<double>(row.trials)},
                        {"median", Finite(row.median)},
                        {"median_ci95", {Finite(row.median_ci.low), Finite(row.median_ci.high)}},
                        {"q25", Finite(row.q25)},
                        {"q75", Finite(row.q75)},
                        {"p90", Finite(row.p90)},
                        {"p90_ci95", {Finite(row.p90_ci.low), Finite(row.p90_ci.high)}},
                        {"mean_containers_visited", row.mean_containers},
                        {"mean_cost", row.mean_cost},
                        {"mean_cost_ci95", {row.mean_cost_ci.low, row.mean_cost_ci.high}},
                        {"outcomes", row.outcomes->ToJson()},
                        {"ms_per_decision", row.ms_per_decision},
                        {"mean", Finite(row.mean_moved.mean)},
                        {"mean_ci95", Interval95(row.mean_moved)},
                        {"regret_to", row.regret_to ? nlohmann::json(row.regret_to->label) : nlohmann::json(nullptr)},
                        {"regret", row.regret.defined() ? Finite(row.regret.mean) : nlohmann::json(nullptr)},
                        {"regret_ci95", Interval95(row.regret)},
                        {"regret_domains", row.regret.n},
                        {"calibration_pairs", row.calibration.pairs}};
    const auto calibration = [&](const CalibrationStats& c) { return c.pairs ? nlohmann::json(c.ece) : nlohmann::json(nullptr); };
    const auto brier = [&](const CalibrationStats& c) { return c.pairs ? nlohmann::json(c.brier) : nlohmann::json(nullptr); };
    j["ece"] = calibration(row.calibration);
    j["brier"] = brier(row.calibration);
    j["ece_one"] = calibration(row.calibration_one);
    j["brier_one"] = brier(row.calibration_one);
    j["ece_task"] = calibration(row.calibration_task);
    j["brier_task"] = brier(row.calibration_task);
    if (!r.cost_is_items) {
      j["cost_regret"] = row.cost_regret.defined() ? Finite(row.cost_regret.mean) : nlohmann::json(nullptr);
      j["cost_regret_ci95"] = Interval95(row.cost_regret);
    }
    if (r.moving_robot) {
      j["median_motion_s"] = row.motion_median;
      j["mean_motion_s"] = row.mean_motion_s;
      j["mean_motion_s_ci95"] = {row.mean_motion_ci.low, row.mean_motion_ci.high};
      j["mean_arm_planning_s"] = row.mean_arm_planning_s;
      j["removals"] = row.removals;
      j["arm_refusals"] = row.arm_failures_by_kind;
      j["removal_success"] = row.removal_success;
      j["arm_refused_objects"] = row.arm_refused_objects;
      j["object_success"] = row.object_success;
      j["seconds_median"] = Finite(row.seconds_median);
      j["seconds_median_ci95"] = {Finite(row.seconds_median_ci.low), Finite(row.seconds_median_ci.high)};
      j["seconds_p90"] = Finite(row.seconds_p90);
      j["seconds_p90_ci95"] = {Finite(row.seconds_p90_ci.low), Finite(row.seconds_p90_ci.high)};
      j["seconds_mean"] = Finite(row.seconds_mean.mean);
      j["seconds_mean_ci95"] = Interval95(row.seconds_mean);
      j["seconds_regret"] = row.seconds_regret.defined() ? Finite(row.seconds_regret.mean) : nlohmann::json(nullptr);
      j["seconds_regret_ci95"] = Interval95(row.seconds_regret);
    }
    rows_json.push_back(std::move(j));
  }
  // A pair's shares, mean difference and verdict; a_fewer and b_fewer are the shares of domains where each is lower.
  const auto paired = [](const PairedValues& p) {
    return nlohmann::json{{"domains", p.c.domains},
                          {"a_fewer", p.c.a_fewer},
                          {"b_fewer", p.c.b_fewer},
                          {"margin_ci95", {p.c.margin.low, p.c.margin.high}},
                          {"mean_difference", p.difference.defined() ? nlohmann::json(p.difference.mean) : nlohmann::json(nullptr)},
                          {"mean_difference_ci95", Interval95(p.difference)},
                          {"verdict_by", p.difference.defined() ? "mean_difference" : "margin"},
                          {"verdict", p.verdict}};
  };
  nlohmann::json comparisons = nlohmann::json::array();
  for (const PairStats& pair : pairs) {
    nlohmann::json c = {{"target", pair.target->name}, {"a", pair.a->label}, {"b", pair.b->label}};
    c.update(paired(pair.items));
    if (pair.seconds) c["seconds"] = paired(*pair.seconds);
    comparisons.push_back(std::move(c));
  }
  const std::optional<TaskId> task = ParseTaskId(r.task_id);
  return {{"suite", r.suite_name}, {"suite_hash", r.suite_hash},
          {"task_id", r.task_id}, {"task_version", task ? nlohmann::json(task->version) : nlohmann::json(nullptr)},
          {"trials_hash", r.trials_hash}, {"world_hash", r.world_hash}, {"trials", r.trials},
          {"cost_is_items", r.cost_is_items}, {"rows", rows_json}, {"comparisons", comparisons}};
}

// The learning curve of a learning suite, or null.
nlohmann::json Learning(const LoadedResults& r) {
  if (r.sequences == 0) return nullptr;
  LearningCurveInput in;
  in.sequences = r.sequences;
  in.domains_per_sequence = r.domains_per_sequence;
  for (const Entry& p : r.policies) in.policies.push_back(p.label);
  for (const Entry& t : r.targets) in.targets.push_back(t.label);
  for (const auto& [key, group] : r.groups) {
    const auto target = std::find_if(r.targets.begin(), r.targets.end(), [&](const Entry& t) { return t.name == key.first; });
    std::map<int, double>& moved = in.moved[{target->label, key.second}];
    for (const auto& [domain, items] : group.moved_by_domain) {
      if (std::isfinite(items)) moved[domain] = items;
    }
  }
  return LearningCurve(in);
}

std::string LearningMarkdown(const nlohmann::json& learning) {
  if (learning.is_null()) return "";
  const int window = learning["window"].get<int>();
  std::string out = fmt::format(
      "\n## Learning along the sequences\n\n{} sequences of {} domains; mean items moved (both targets) over the "
      "first and the last {} domains of every sequence, the range of the sequences' last-{} means beside it. The "
      "curve is learning_curve.png (data: learning_curve.json).\n\n| policy | first {} | last {} | last {}, by "
      "sequence |\n|---|---:|---:|---|\n",
      learning["sequences"].get<int>(), learning["domains_per_sequence"].get<int>(), window, window, window, window,
      window);
  const auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("-") : fmt::format("{:.2f}", v.get<double>()); };
  for (const nlohmann::json& row : learning["policies"]) {
    std::string by;
    for (const nlohmann::json& m : row["last_sequences"]) by += (by.empty() ? "" : ", ") + fmt::format("{:.2f}", m.get<double>());
    out += fmt::format("| {} | {} | {} | {} |\n", row["label"].get<std::string>(), show(row["first_mean"]),
                       show(row["last_mean"]), by);
  }
  return out;
}

// Why a suite tagged paper-fig4 does not measure the paper's Fig. 4a setting (the shelf world, 10 containers, unit
// costs, Systematic searching for the cup), or "" when it does: a copied suite keeps the tag, and the paper's
// numbers must not appear beside a different experiment's.
std::string DiffersFromPaper(const nlohmann::json& suite) {
  const auto value = [&](const char* key) { return suite.contains(key) ? suite[key] : nlohmann::json(); };
  // Unset keys take the defaults: the shelf world, 10 containers, unit costs.
  if (!value("world").is_null() && value("world") != "shelf") return "its world is " + value("world").dump() + ", not \"shelf\"";
  const nlohmann::json generator = value("generator").is_object() ? value("generator") : nlohmann::json::object();
  if (generator.contains("containers") && generator["containers"] != 10) {
    return "its generator.containers is " + generator["containers"].dump() + ", not 10";
  }
  for (const char* key : {"min_fill", "max_fill", "concentration"}) {
    if (generator.contains(key)) return std::string("it sets generator.") + key;
  }
  if (!value("cost_model").is_null() && value("cost_model") != "unit") return "its cost_model is " + value("cost_model").dump();
  const nlohmann::json policies = value("policies"), targets = value("targets");
  const auto has = [](const nlohmann::json& list, const char* key, const char* name) {
    if (!list.is_array()) return false;
    return std::any_of(list.begin(), list.end(), [&](const nlohmann::json& e) { return e.is_object() && e.value(key, "") == name; });
  };
  if (!has(policies, "name", "systematic")) return "it runs no systematic policy";
  if (!has(targets, "type", "cup")) return "it has no cup target";
  return "";
}

// A mean for a table cell: "–" where undefined, "never" where a trial never found the target; signed for a regret.
std::string ShowMean(const MeanStats& m, bool sign = false) {
  if (!m.defined()) return "–";
  if (!std::isfinite(m.mean)) return "never";
  return sign ? fmt::format("{:+.2f}", m.mean) : fmt::format("{:.2f}", m.mean);
}
std::string ShowInterval(const MeanStats& m, bool sign = false) {
  if (!m.defined() || !std::isfinite(m.mean)) return "–";
  return sign ? fmt::format("{:+.2f} to {:+.2f}", m.ci.low, m.ci.high) : fmt::format("{:.2f}–{:.2f}", m.ci.low, m.ci.high);
}

std::string ReportMarkdown(const LoadedResults& r, const std::vector<RowStats>& rows,
                           const std::vector<PairStats>& pairs) {
  std::string table =
      "| target | policy | trials | found | mean | 95% CI | regret to oracle | 95% CI | median | 95% CI | IQR | 90th pct "
      "| 95% CI | containers visited | ms / decision |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string calibration =
      "| target | policy | pairs | ECE, P(target in c) | Brier | ECE, P(the one target is in c) | Brier | ECE, "
      "P(target in c \\| some target) | Brier |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string motion_table =
      "| target | policy | motion s / trial (median) | IQR | arm planning s / trial | removals done | arm refusals | "
      "removal success | objects left by the arm | object success | refusals by kind |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const RowStats& row : rows) {
    table += fmt::format("| {} ({}) | {} | {} | {:.1f}% | {} | {} | {} | {} | {} | {}–{} | {}–{} | {} | {}–{} | {:.2f} | {:.2f} |\n",
                         row.target->name, row.target->label, row.policy->label, row.trials,
                         100.0 * static_cast<double>(row.found) / static_cast<double>(row.trials),
                         ShowMean(row.mean_moved), ShowInterval(row.mean_moved), ShowMean(row.regret, true),
                         ShowInterval(row.regret, true), Show(row.median), Show(row.median_ci.low),
                         Show(row.median_ci.high), Show(row.q25), Show(row.q75), Show(row.p90), Show(row.p90_ci.low),
                         Show(row.p90_ci.high), row.mean_containers,
                         row.ms_per_decision);
    if (row.calibration.pairs > 0) {
      calibration += fmt::format("| {} ({}) | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n",
                                 row.target->name, row.target->label, row.policy->label, row.calibration.pairs,
                                 row.calibration.ece, row.calibration.brier, row.calibration_one.ece,
                                 row.calibration_one.brier, row.calibration_task.ece, row.calibration_task.brier);
    }
    if (!r.moving_robot) continue;
    std::string kinds;
    for (const auto& [kind, count] : row.arm_failures_by_kind) {
      kinds += (kinds.empty() ? "" : ", ") + fmt::format("{} {}", kind, count);
    }
    motion_table += fmt::format("| {} ({}) | {} | {:.1f} | {:.1f}–{:.1f} | {:.2f} | {} | {} | {:.1f}% | {} | {:.1f}% | {} |\n",
                                row.target->name, row.target->label, row.policy->label, row.motion_median,
                                row.motion_q25, row.motion_q75, row.mean_arm_planning_s, row.removals,
                                row.arm_failures, 100.0 * row.removal_success, row.arm_refused_objects,
                                100.0 * row.object_success, kinds.empty() ? "–" : kinds);
  }
  std::string outcomes =
      "| target | policy | trials | how they ended | refusals by kind | most common reasons (trials) |\n"
      "|---|---|---:|---|---|---|\n";
  std::string costs = std::string("| target | policy | mean cost | 95% CI | regret to oracle (cost) | 95% CI |") +
                      (r.moving_robot ? " robot s / trial (mean) | 95% CI |" : "") + "\n|---|---|---:|---:|---:|---:|" +
                      (r.moving_robot ? "---:|---:|" : "") + "\n";
  for (const RowStats& row : rows) {
    const nlohmann::json o = row.outcomes->ToJson();
    std::string statuses, refusals, reasons;
    for (const auto& [name, n] : o["statuses"].items()) statuses += (statuses.empty() ? "" : ", ") + fmt::format("{} {}", n.get<int>(), name);
    for (const auto& [kind, n] : o["refusals"].items()) refusals += (refusals.empty() ? "" : ", ") + fmt::format("{} {}", kind, n.get<int>());
    for (const auto& reason : o["reasons"]) {
      std::string text = reason["reason"].get<std::string>();
      for (char& c : text) c = c == '|' ? '/' : c;  // a table cell
      reasons += (reasons.empty() ? "" : "; ") +
                 fmt::format("{}: {} ({})", reason["status"].get<std::string>(), text, reason["trials"].get<int>());
    }
    outcomes += fmt::format("| {} ({}) | {} | {} | {} | {} | {} |\n", row.target->name, row.target->label,
                            row.policy->label, row.trials, statuses, refusals.empty() ? "–" : refusals,
                            reasons.empty() ? "–" : reasons);
    costs += fmt::format("| {} ({}) | {} | {:.2f} | {:.2f}–{:.2f} | {} | {} |", row.target->name, row.target->label,
                         row.policy->label, row.mean_cost, row.mean_cost_ci.low, row.mean_cost_ci.high,
                         ShowMean(row.cost_regret, true), ShowInterval(row.cost_regret, true));
    if (r.moving_robot) {
      costs += fmt::format(" {:.1f} | {:.1f}–{:.1f} |", row.mean_motion_s, row.mean_motion_ci.low, row.mean_motion_ci.high);
    }
    costs += "\n";
  }
  // The orderings by items moved, or by a moving robot's seconds ("fewer" then reads "less": fewer seconds).
  const auto orderings = [&](bool seconds) {
    std::string out = fmt::format(
        "| target | A | B | domains | mean A − B{0} | 95% CI | A {1} | B {1} | margin (A {1} − B {1}), 95% CI | verdict |\n"
        "|---|---|---|---:|---:|---:|---:|---:|---:|---|\n",
        seconds ? " (s)" : "", seconds ? "sooner" : "fewer");
    for (const PairStats& pair : pairs) {
      const PairedValues& p = seconds ? *pair.seconds : pair.items;
      out += fmt::format("| {} ({}) | {} | {} | {} | {} | {} | {:.1f}% | {:.1f}% | {:+.3f} to {:+.3f} | {}{} |\n",
                         pair.target->name, pair.target->label, pair.a->label, pair.b->label, p.c.domains,
                         ShowMean(p.difference, true), ShowInterval(p.difference, true), 100.0 * p.c.a_fewer,
                         100.0 * p.c.b_fewer, p.c.margin.low, p.c.margin.high, p.verdict,
                         p.difference.defined() ? "" : " (by the shares)");
    }
    return out;
  };
  std::string report = fmt::format("# {} — {} trials\n\n", r.suite_name, r.trials);
  if (r.moving_robot) {
    // The robot's time leads: what a removal really costs, the paper's cost-per-item argument made real.
    std::string seconds =
        "| target | policy | trials | found | median s | 95% CI | 90th pct s | 95% CI | mean s | 95% CI | regret to "
        "oracle (s) | 95% CI | items moved, median | items moved, mean |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const RowStats& row : rows) {
      seconds += fmt::format("| {} ({}) | {} | {} | {:.1f}% | {} | {}–{} | {} | {}–{} | {} | {} | {} | {} | {} | {} |\n",
                             row.target->name, row.target->label, row.policy->label, row.trials,
                             100.0 * static_cast<double>(row.found) / static_cast<double>(row.trials),
                             Show(row.seconds_median), Show(row.seconds_median_ci.low), Show(row.seconds_median_ci.high),
                             Show(row.seconds_p90), Show(row.seconds_p90_ci.low), Show(row.seconds_p90_ci.high),
                             ShowMean(row.seconds_mean), ShowInterval(row.seconds_mean), ShowMean(row.seconds_regret, true),
                             ShowInterval(row.seconds_regret, true), Show(row.median), ShowMean(row.mean_moved));
    }
    report += fmt::format("## Robot seconds to find the target\n\nSeconds the robot moved until the target was seen "
                          "(arm motions as executed, drives, carries and looks as charged; lower is better), with the "
                          "items moved beside them. Trials that never found it count as never. Regret to oracle: the "
                          "policy's seconds minus the oracle's on the same domains (those where the oracle found the "
                          "target). 95% CI: percentile bootstrap over the trials or the domains (regret), {} "
                          "resamples.\n\n",
                          kResamples);
    report += seconds + "\n## Items moved\n\n";
  }
  report += "Items moved until the target was seen (lower is better). Trials that never found it count as never (a "
            "percentile they reach reads \"never\").\n\n";
  report += table;
  if (std::find(r.tags.begin(), r.tags.end(), "paper-fig4") != r.tags.end()) {
    const std::string differs = DiffersFromPaper(r.suite_json);
    report += differs.empty()
                  ? "\nPaper (Wong et al. 2013, Fig. 4a): Systematic, small target: median 12, 90% of trials within 20.\n"
                  : "\nThe suite is tagged paper-fig4, but " + differs + ", so the paper's numbers are not shown.\n";
  }
  report += fmt::format("\nMean: items moved per trial; a trial that never found the target makes it \"never\". "
                        "Regret to oracle: the policy's items moved minus the oracle's on the same domains (those "
                        "where the oracle found the target), mean over domains; \"–\" where the suite runs no "
                        "oracle. 95% CI: percentile bootstrap over the trials (mean, median, 90th percentile) or the domains (regret), "
                        "{} resamples.\n",
                        kResamples);
  if (!r.cost_is_items) {
    report += fmt::format("\n## Costs\n\nWhat the world charged per trial (its cost model: volume, or the seconds the "
                          "robot moved), which cost-aware policies minimise; mean with a percentile-bootstrap 95% "
                          "interval over the trials ({} resamples).\n\n",
                          kResamples);
    report += costs;
  }
  report += "\n## How trials ended\n\nEach trial's status (found; gave_up: the policy had nothing left to try; budget: "
            "max_removals reached; stalled: looks that showed nothing new; policy_error: refused actions in a row; "
            "policy_failure: the policy threw; physics_unstable: the simulation diverged), the world's refusals by "
            "kind, and the most common reasons given by the trials that were not found.\n\n";
  report += outcomes;
  if (std::any_of(rows.begin(), rows.end(), [](const RowStats& row) { return row.calibration.pairs > 0; })) {
    report += "\n## Calibration\n\nHow well the policies' beliefs match where targets really were, over every "
              "decision and container: the expected calibration error (10 equal bins of the prediction) and the "
              "Brier score, of P(target in c) (each container on its own, as the model computes it), of P(the "
              "one target is in c) (the same belief conditioned on the domain hiding exactly one target) and of "
              "P(target in c | some container hides one) (conditioned on the task's own statement, which allows "
              "more than one). Lower is better; see reliability.png, reliability_one.png and "
              "reliability_task.png.\n\n";
    report += calibration;
  }
  if (r.moving_robot) {
    report += "\n## Robot motion\n\nSeconds the robot moved per trial (arm motions as executed, drives and the "
              "carry as charged; the world's cost), wall-clock seconds of arm planning per trial, and the removals "
              "the arm did against those it was asked for and refused (no_ik, no_path, dropped, arm_collision). A "
              "refused removal is often asked for again after the next one, so the removal success counts attempts; "
              "the object success counts objects: removals done against those plus the objects the arm refused and "
              "never took out.\n\n";
    report += motion_table;
  }
  if (!pairs.empty()) {
    report += fmt::format("\n## Orderings\n\nEach pair of policies on the domains both ran: the mean over domains "
                          "of A's items moved minus B's, the share of domains where each moved fewer items (never "
                          "found counts as more than any number; ties are neither), and bootstrap intervals over "
                          "domains ({} resamples) of both. The verdict names the policy that moves fewer when the "
                          "mean difference's interval excludes 0; where one of the two never found the target on "
                          "some domain the mean is undefined, and the verdict goes by the shares' interval.\n\n",
                          kResamples);
    report += orderings(false);
  }
  if (!pairs.empty() && r.moving_robot) {
    report += fmt::format("\n## Orderings by robot seconds\n\nThe same pairs by the seconds the robot moved until it "
                          "saw the target: the mean over domains of A's seconds minus B's, the share of domains where "
                          "each took less time, and their bootstrap intervals ({} resamples); the verdict names the "
                          "policy that finds the target sooner when the interval excludes 0.\n\n",
                          kResamples);
    report += orderings(true);
  }
  return report;
}

}  // namespace

// Load, aggregate, compare, render.
nlohmann::json WriteReport(const ReportOptions& options) {
  LoadedResults results = LoadResults(options.dir);
  uint64_t bootstrap_seed = kBootstrapSeed;
  const std::vector<RowStats> rows = Aggregate(results, &bootstrap_seed);
  const std::vector<PairStats> pairs = Compare(results, &bootstrap_seed);
  nlohmann::json summary = SummaryJson(results, rows, pairs);
  const nlohmann::json learning = Learning(results);
  std::string report = ReportMarkdown(results, rows, pairs) + LearningMarkdown(learning);
  if (!learning.is_null()) {
    summary["learning"] = learning;
    WriteFileAtomically(options.dir + "/learning_curve.json", learning.dump(1) + "\n");
  }
  WriteFileAtomically(options.dir + "/summary.json", summary.dump(2) + "\n");
  if (options.plots) {
    report += "\n";
    for (const Entry& target : results.targets) {
      report += fmt::format("![{0}](fig4_{0}.png) ", FileLabel(target.label));
      if (results.moving_robot) report += fmt::format("![{0}, robot seconds](seconds_{0}.png) ", FileLabel(target.label));
    }
    report += "\n\n![footprint](fig5_footprint.png) ![reliability](reliability.png) ![reliability, the one "
              "target](reliability_one.png) ![reliability, given some target](reliability_task.png)\n";
    if (!learning.is_null()) report += "\n![learning curve](learning_curve.png)\n";
    RunPythonScript("bench_report.py", kBenchReportPlotScript, {results.trials_path, results.context_path, options.dir});
  }
  WriteFileAtomically(options.dir + "/report.md", report);
  return summary;
}

}  // namespace rummage
