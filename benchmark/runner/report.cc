#include "benchmark/runner/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "benchmark/plots/python_plot.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "benchmark/runner/results_store.h"

extern const char* const kBenchReportPlotScript;

namespace rummage {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Linear-interpolated percentile (0..100) of sorted values; infinite if it falls among never-found trials.
double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNever;
  const double position = q / 100.0 * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(position)), hi = std::min(lo + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lo);
  if (fraction == 0.0) return sorted[lo];
  if (std::isinf(sorted[hi]) || std::isinf(sorted[lo])) return kNever;
  return sorted[lo] + (position - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::string Show(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "never"; }

struct Group {
  std::vector<double> moved;  // infinity = not found
  double containers = 0, cost = 0, planning_ms = 0;
  size_t decisions = 0, found = 0;
  std::vector<double> p;
  std::vector<int> truth;
};

}  // namespace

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
  const JsonField suite(context.at("suite"), context_path, "suite");
  std::ifstream in(trials_path);
  if (!in) throw InputError(trials_path, "", "cannot open trial records");
  std::map<std::pair<std::string, std::string>, Group> groups;  // (target, policy)
  std::string line;
  size_t trials = 0, line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    nlohmann::json record;
    try {
      record = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      if (in.peek() == EOF) break;  // a torn last line of a killed run
      throw InputError(trials_path, "line " + std::to_string(line_number), "malformed trial record");
    }
    try {
      Group& g = groups[{record.at("target").get<std::string>(),
                         record.value("policy_label", record.at("policy").get<std::string>())}];
      const bool found = record.at("found").get<bool>();
      g.moved.push_back(found ? record.at("items_moved").get<double>() : kNever);
      g.found += found ? 1 : 0;
      g.containers += record.at("containers_visited").get<double>();
      g.cost += record.at("cost").get<double>();
      g.decisions += record.at("decisions").get<size_t>();
      g.planning_ms += record.at("timing").at("planning_ms_total").get<double>();
      const auto& p = record.at("calibration").at("p");
      const auto& in_c = record.at("calibration").at("in");
      if (p.size() != in_c.size()) throw InputError(trials_path, "line " + std::to_string(line_number), "calibration.p and calibration.in differ in length");
      for (double v : p) g.p.push_back(v);
      for (int y : in_c) g.truth.push_back(y);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(trials_path, "line " + std::to_string(line_number), std::string("bad trial record: ") + e.what());
    }
    ++trials;
  }
  if (trials == 0) throw InputError(trials_path, "", "no trial records yet: run `rummage bench run` first");

  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "| target | policy | trials | found | median | IQR | 90th pct | containers visited | ms / decision | ECE |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& target : suite["targets"].value()) {
    for (const auto& policy : suite["policies"].value()) {
      const std::string target_name = target.at("type"), policy_name = policy.at("name");
      const auto it = groups.find({target_name, policy.value("label", policy_name)});
      if (it == groups.end()) continue;
      Group& g = it->second;
      std::sort(g.moved.begin(), g.moved.end());
      const double n = static_cast<double>(g.moved.size());
      const double median = Percentile(g.moved, 50), q25 = Percentile(g.moved, 25), q75 = Percentile(g.moved, 75),
                   p90 = Percentile(g.moved, 90);
      const double ms = g.decisions ? g.planning_ms / static_cast<double>(g.decisions) : 0.0;
      const bool calibrated = !g.p.empty();
      const double ece = calibrated ? ExpectedCalibrationError(g.p, g.truth) : 0.0;
      const std::string label = policy.value("label", policy_name);
      rows.push_back({{"target", target_name},
                      {"target_label", target.value("label", target_name)},
                      {"policy", policy_name},
                      {"policy_label", label},
                      {"trials", g.moved.size()},
                      {"found_fraction", static_cast<double>(g.found) / n},
                      {"median", Finite(median)},
                      {"q25", Finite(q25)},
                      {"q75", Finite(q75)},
                      {"p90", Finite(p90)},
                      {"mean_containers_visited", g.containers / n},
                      {"mean_cost", g.cost / n},
                      {"ms_per_decision", ms},
                      {"ece", calibrated ? nlohmann::json(ece) : nlohmann::json(nullptr)},
                      {"calibration_pairs", g.p.size()}});
      table += fmt::format("| {} ({}) | {} | {} | {:.1f}% | {} | {}–{} | {} | {:.2f} | {:.2f} | {} |\n",
                           target_name, target.value("label", target_name), label, g.moved.size(),
                           100.0 * static_cast<double>(g.found) / n, Show(median), Show(q25), Show(q75), Show(p90),
                           g.containers / n, ms, calibrated ? fmt::format("{:.3f}", ece) : "–");
    }
  }
  const nlohmann::json summary = {{"suite", suite["name"].value()}, {"suite_hash", context.at("suite_hash")},
                                  {"trials", trials}, {"rows", rows}};
  std::string report = fmt::format("# {} — {} trials\n\nItems moved until the target was seen (lower is better). "
                                   "Trials that never found it count as never (a percentile they reach reads "
                                   "\"never\").\n\n",
                                   suite["name"].AsString(), trials);
  report += table;
  report += "\nPaper (Wong et al. 2013, Fig. 4a): Systematic, small target: median 12, 90% of trials within 20.\n";
  report += "\nECE: expected calibration error of the policy's P(target in container) over all decisions and "
            "containers (10 bins); see reliability.png.\n";
  WriteFileAtomically(options.dir + "/summary.json", summary.dump(2) + "\n");
  if (options.plots) {
    report += "\n";
    for (const auto& target : suite["targets"].value()) {
      std::string label = target.value("label", target.at("type").get<std::string>());
      for (char& c : label) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
      }
      report += fmt::format("![{0}](fig4_{0}.png) ", label);
    }
    report += "\n\n![footprint](fig5_footprint.png) ![reliability](reliability.png)\n";
    RunPythonScript("bench_report.py", kBenchReportPlotScript, {trials_path, context_path, options.dir});
  }
  WriteFileAtomically(options.dir + "/report.md", report);
  return summary;
}

}  // namespace rummage
