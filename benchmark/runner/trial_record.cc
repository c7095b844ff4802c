#include "benchmark/runner/trial_record.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

double Round(double value, double scale) { return std::round(value * scale) / scale; }

std::map<std::string, int> Counts(const JsonField& field) {
  field.ExpectObject();
  std::map<std::string, int> counts;
  for (const auto& [key, value] : field.value().items()) counts[key] = field[key].AsNonNegativeInt32();
  return counts;
}

}  // namespace

int TrialRecord::containers_visited() const {
  std::set<int> visited;
  for (const Removal& r : removals) visited.insert(r.container);
  return static_cast<int>(visited.size());
}

double TrialRecord::planning_ms_total() const {
  double total = 0.0;
  for (double ms : planning_ms) total += ms;
  return total;
}

nlohmann::json TrialRecord::ToJson() const {
  nlohmann::json removals_json = nlohmann::json::array();
  for (const Removal& r : removals) removals_json.push_back({{"container", r.container}, {"type", r.type}});
  std::vector<double> p, ms;
  for (double v : calibration_p) p.push_back(Round(v, 1e4));
  for (double v : planning_ms) ms.push_back(Round(v, 1e3));
  return {{"schema_version", kSchemaVersion},
          {"trial", trial},
          {"policy", policy},
          {"policy_label", policy_label},
          {"target", target},
          {"target_label", target_label},
          {"domain", domain},
          {"seed", seed},
          {"found", found()},
          {"status", EpisodeStatusName(status)},
          {"status_detail", status_detail},
          {"items_moved", items_moved()},
          {"containers_visited", containers_visited()},
          {"looks", looks},
          {"cost", Round(cost, 1e6)},
          {"decisions", decisions},
          {"refusals", refusals},
          {"refusals_by_kind", refusals_by_kind},
          {"arm_refused_objects", arm_refused_objects},
          {"max_disturbance_m", Round(max_disturbance_m, 1e6)},
          {"sim_time", Round(sim_time, 1e6)},
          {"motion_s", Round(motion_s, 1e6)},
          {"physics_warnings", physics_warnings},
          {"domain_redraws", domain_redraws},
          {"removals", removals_json},
          {"calibration", {{"p", p}, {"in", calibration_in}}},
          {"timing", {{"planning_ms", ms}, {"planning_ms_total", Round(planning_ms_total(), 1e3)},
                      {"arm_planning_s", Round(arm_planning_s, 1e6)}}}};
}

TrialRecord TrialRecord::FromJson(const nlohmann::json& json, const std::string& source, const std::string& field) {
  const JsonField root(json, source, field);
  root.ExpectObject();
  if (!root.Has("schema_version")) {
    root.Fail("a trial record without schema_version (written by rummage before 0.2); use a new results directory");
  }
  const int64_t version = root["schema_version"].AsNonNegativeInt();
  if (version != kSchemaVersion) {
    root["schema_version"].Fail("trial record schema " + std::to_string(version) + ", this rummage reads " +
                                std::to_string(kSchemaVersion));
  }
  TrialRecord r;
  r.trial = static_cast<size_t>(root["trial"].AsNonNegativeInt());
  r.policy = root["policy"].AsString();
  r.policy_label = root["policy_label"].AsString();
  r.target = root["target"].AsString();
  r.target_label = root["target_label"].AsString();
  r.domain = root["domain"].AsNonNegativeInt32();
  r.seed = root["seed"].AsUint64();
  const std::string status = root["status"].AsString();
  if (!ParseEpisodeStatus(status, &r.status)) root["status"].Fail("unknown status '" + status + "'");
  if (r.status == EpisodeStatus::kNotRun) root["status"].Fail("a trial record of an episode that never ran");
  r.status_detail = root["status_detail"].AsString();
  r.looks = root["looks"].AsNonNegativeInt32();
  r.cost = root["cost"].AsFiniteDouble();
  r.decisions = root["decisions"].AsNonNegativeInt32();
  r.refusals = root["refusals"].AsNonNegativeInt32();
  r.refusals_by_kind = Counts(root["refusals_by_kind"]);
  r.arm_refused_objects = root["arm_refused_objects"].AsNonNegativeInt32();
  r.max_disturbance_m = root["max_disturbance_m"].AsFiniteDouble();
  r.sim_time = root["sim_time"].AsFiniteDouble();
  r.motion_s = root["motion_s"].AsFiniteDouble();
  r.arm_planning_s = root["timing"]["arm_planning_s"].AsFiniteDouble();
  r.physics_warnings = Counts(root["physics_warnings"]);
  r.domain_redraws = static_cast<uint64_t>(root["domain_redraws"].AsNonNegativeInt());
  const JsonField removals = root["removals"];
  removals.ExpectArray();
  for (size_t i = 0; i < removals.Size(); ++i) {
    r.removals.push_back({removals[i]["container"].AsNonNegativeInt32(), removals[i]["type"].AsString()});
  }
  const JsonField calibration = root["calibration"];
  const JsonField p = calibration["p"], in = calibration["in"];
  r.calibration_p = p.AsFiniteDoubles(0);
  in.ExpectArray();
  for (size_t i = 0; i < in.Size(); ++i) {
    const int64_t y = in[i].AsNonNegativeInt();
    if (y > 1) in[i].Fail("expected 0 or 1");
    r.calibration_in.push_back(static_cast<int>(y));
  }
  if (r.calibration_p.size() != r.calibration_in.size()) calibration.Fail("p and in differ in length");
  r.planning_ms = root["timing"]["planning_ms"].AsFiniteDoubles(0);
  // Derived fields must agree with what they are derived from (a hand-edited record would mislead the report).
  if (root["found"].value() != nlohmann::json(r.found())) root["found"].Fail("disagrees with status");
  if (root["items_moved"].AsNonNegativeInt() != r.items_moved()) root["items_moved"].Fail("disagrees with removals");
  if (r.arm_refused_objects > r.refusals) root["arm_refused_objects"].Fail("more objects refused than refusals");
  return r;
}

}  // namespace rummage
