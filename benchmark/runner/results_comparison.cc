#include "benchmark/runner/results_comparison.h"

#include <fmt/format.h>

namespace rummage {
namespace {

std::string Side(const std::string& dir, const nlohmann::json& s) {
  const std::string id = s.value("task_id", "");
  return fmt::format("{} ({}, trials {}, world {})", dir, id.empty() ? "no task id" : id,
                     s.value("trials_hash", "").empty() ? "unrecorded" : s.value("trials_hash", ""),
                     s.value("world_hash", "").empty() ? "unrecorded" : s.value("world_hash", ""));
}

std::string Number(const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.2f}", v.get<double>()) : "-"; }

}  // namespace

ResultsComparison CompareResults(const std::string& dir_a, const nlohmann::json& a, const std::string& dir_b,
                                 const nlohmann::json& b) {
  ResultsComparison c;
  const std::string ta = a.value("trials_hash", ""), tb = b.value("trials_hash", "");
  if (ta.empty() || tb.empty()) {
    c.reason = "not comparable: " + Side(dir_a, a) + " vs " + Side(dir_b, b) +
               ": results written before trials were hashed (run them again)";
  } else if (ta != tb) {
    c.reason = "not comparable: " + Side(dir_a, a) + " and " + Side(dir_b, b) + " ran different trials";
  } else if (a.value("world_hash", "") != b.value("world_hash", "")) {
    c.reason = "not comparable: " + Side(dir_a, a) + " and " + Side(dir_b, b) + " ran on different world files";
  } else {
    c.comparable = true;
  }
  c.json = {{"a", dir_a}, {"b", dir_b}, {"comparable", c.comparable}, {"reason", c.reason},
            {"rows", nlohmann::json::array()}};
  if (!c.comparable) return c;
  for (const nlohmann::json& ra : a.at("rows")) {
    // The row of B with the same target and policy label, else the same policy name (a suite's "Sim+Geom" and
    // bench.run's "sim-geom" are one policy).
    const nlohmann::json* match = nullptr;
    for (const bool by_label : {true, false}) {
      for (const nlohmann::json& rb : b.at("rows")) {
        if (match == nullptr && ra.at("target") == rb.at("target") &&
            (by_label ? ra.at("policy_label") == rb.at("policy_label") : ra.at("policy") == rb.at("policy"))) {
          match = &rb;
        }
      }
    }
    if (match != nullptr) {
      const nlohmann::json& rb = *match;
      c.json["rows"].push_back({{"target", ra.at("target")},
                                {"policy_label", ra.at("policy_label")},
                                {"trials_a", ra.at("trials")},
                                {"trials_b", rb.at("trials")},
                                {"median_a", ra.at("median")},
                                {"median_b", rb.at("median")},
                                {"mean_cost_a", ra.at("mean_cost")},
                                {"mean_cost_b", rb.at("mean_cost")},
                                {"found_fraction_a", ra.at("found_fraction")},
                                {"found_fraction_b", rb.at("found_fraction")}});
    }
  }
  return c;
}

std::string ResultsComparison::Markdown() const {
  if (!comparable) return reason + "\n";
  std::string out = fmt::format("# {} vs {}\n\nSame trials and world files. Rows present in both:\n\n",
                                json.at("a").get<std::string>(), json.at("b").get<std::string>());
  out += "| target | policy | trials A | trials B | median A | median B | mean cost A | mean cost B | found A | found B |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& r : json.at("rows")) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.1f} % | {:.1f} % |\n",
                       r.at("target").get<std::string>(), r.at("policy_label").get<std::string>(),
                       r.at("trials_a").get<size_t>(), r.at("trials_b").get<size_t>(), Number(r.at("median_a")),
                       Number(r.at("median_b")), Number(r.at("mean_cost_a")), Number(r.at("mean_cost_b")),
                       100.0 * r.at("found_fraction_a").get<double>(), 100.0 * r.at("found_fraction_b").get<double>());
  }
  if (json.at("rows").empty()) out += "(no (target, policy) row in common)\n";
  return out;
}

}  // namespace rummage
