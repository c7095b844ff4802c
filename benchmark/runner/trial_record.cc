#include "benchmark/runner/trial_record.h"

#include <cmath>
#include <functional>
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

// One key of the record: its place in the JSON (a dotted key lives in a nested object: "timing.planning_ms"), how
// it is written, and how it is read into the record. A derived key (found, items_moved, ...) is written from what
// it derives from; reading it checks that it agrees, once every stored key has been read (a written-only key has no
// read, and may be missing).
struct Field {
  std::string key;
  std::function<nlohmann::json(const TrialRecord&)> write;
  std::function<void(const JsonField&, TrialRecord&)> read;
  bool derived = false;
};

// Accessors are generic lambdas returning a reference (as OptionList's): [](auto& r) -> auto& { return r.seed; }.
template <typename Get>
Field Text(const char* key, Get get) {
  return {key, [get](const TrialRecord& r) { return nlohmann::json(get(r)); },
          [get](const JsonField& v, TrialRecord& r) { get(r) = v.AsString(); }};
}
template <typename Get>
Field Count(const char* key, Get get) {
  return {key, [get](const TrialRecord& r) { return nlohmann::json(get(r)); },
          [get](const JsonField& v, TrialRecord& r) { get(r) = v.AsNonNegativeInt32(); }};
}
// Written to `scale` (1e6: a micrometre, a microsecond), so records compare equal across machines' last digits.
template <typename Get>
Field Real(const char* key, Get get, double scale) {
  return {key, [get, scale](const TrialRecord& r) { return nlohmann::json(Round(get(r), scale)); },
          [get](const JsonField& v, TrialRecord& r) { get(r) = v.AsFiniteDouble(); }};
}
// A list of probabilities, written to 4 decimals.
template <typename Get>
Field Probabilities(const char* key, Get get) {
  return {key,
          [get](const TrialRecord& r) {
            std::vector<double> p;
            for (double v : get(r)) p.push_back(Round(v, 1e4));
            return nlohmann::json(p);
          },
          [get](const JsonField& v, TrialRecord& r) { get(r) = v.AsFiniteDoubles(0); }};
}
template <typename Get>
Field CountsByName(const char* key, Get get) {
  return {key, [get](const TrialRecord& r) { return nlohmann::json(get(r)); },
          [get](const JsonField& v, TrialRecord& r) { get(r) = Counts(v); }};
}
template <typename Value>
Field Derived(const char* key, Value value, const char* disagrees) {
  return {key, [value](const TrialRecord& r) { return nlohmann::json(value(r)); },
          [value, disagrees](const JsonField& v, TrialRecord& r) {
            if (v.value() != nlohmann::json(value(r))) v.Fail(std::string("disagrees with ") + disagrees);
          },
          true};
}

template <typename Value>
Field WrittenOnly(const char* key, Value value) {
  return {key, [value](const TrialRecord& r) { return nlohmann::json(value(r)); }, {}, true};
}

// Every key of a record, in the order a record is checked (the first bad one is reported).
const std::vector<Field>& Fields() {
  static const std::vector<Field> kFields = [] {
    std::vector<Field> f;
    f.push_back({"schema_version", [](const TrialRecord&) { return nlohmann::json(TrialRecord::kSchemaVersion); },
                 [](const JsonField&, TrialRecord&) {}});  // checked before anything else (FromJson)
    f.push_back({"trial", [](const TrialRecord& r) { return nlohmann::json(r.trial); },
                 [](const JsonField& v, TrialRecord& r) { r.trial = static_cast<size_t>(v.AsNonNegativeInt()); }});
    f.push_back(Text("policy", [](auto& r) -> auto& { return r.policy; }));
    f.push_back(Text("policy_label", [](auto& r) -> auto& { return r.policy_label; }));
    f.push_back(Text("target", [](auto& r) -> auto& { return r.target; }));
    f.push_back(Text("target_label", [](auto& r) -> auto& { return r.target_label; }));
    f.push_back(Count("domain", [](auto& r) -> auto& { return r.domain; }));
    f.push_back({"seed", [](const TrialRecord& r) { return nlohmann::json(r.seed); },
                 [](const JsonField& v, TrialRecord& r) { r.seed = v.AsUint64(); }});
    f.push_back({"status", [](const TrialRecord& r) { return nlohmann::json(EpisodeStatusName(r.episode.status)); },
                 [](const JsonField& v, TrialRecord& r) {
                   const std::string status = v.AsString();
                   if (!ParseEpisodeStatus(status, &r.episode.status)) v.Fail("unknown status '" + status + "'");
                   if (r.episode.status == EpisodeStatus::kNotRun) v.Fail("a trial record of an episode that never ran");
                 }});
    f.push_back(Text("status_detail", [](auto& r) -> auto& { return r.episode.detail; }));
    f.push_back(Count("looks", [](auto& r) -> auto& { return r.episode.looks; }));
    f.push_back(Real("cost", [](auto& r) -> auto& { return r.episode.cost; }, 1e6));
    f.push_back(Count("refusals", [](auto& r) -> auto& { return r.episode.refusals; }));
    f.push_back(CountsByName("refusals_by_kind", [](auto& r) -> auto& { return r.episode.refusals_by_kind; }));
    f.push_back(Count("arm_refused_objects", [](auto& r) -> auto& { return r.episode.arm_refused_objects; }));
    f.push_back(Real("max_disturbance_m", [](auto& r) -> auto& { return r.episode.max_disturbance_m; }, 1e6));
    f.push_back(Real("sim_time", [](auto& r) -> auto& { return r.episode.sim_time; }, 1e6));
    f.push_back(Real("motion_s", [](auto& r) -> auto& { return r.episode.motion_s; }, 1e6));
    f.push_back(Real("timing.arm_planning_s", [](auto& r) -> auto& { return r.episode.arm_planning_s; }, 1e6));
    f.push_back(CountsByName("physics_warnings", [](auto& r) -> auto& { return r.episode.physics_warnings; }));
    f.push_back({"domain_redraws", [](const TrialRecord& r) { return nlohmann::json(r.domain_redraws); },
                 [](const JsonField& v, TrialRecord& r) { r.domain_redraws = static_cast<uint64_t>(v.AsNonNegativeInt()); }});
    f.push_back({"removals",
                 [](const TrialRecord& r) {
                   nlohmann::json removals = nlohmann::json::array();
                   for (size_t i = 0; i < r.episode.removals.size(); ++i) {
                     removals.push_back({{"container", r.episode.removals[i].container},
                                         {"type", i < r.removed_types.size() ? r.removed_types[i] : ""}});
                   }
                   return removals;
                 },
                 [](const JsonField& v, TrialRecord& r) {
                   v.ExpectArray();
                   for (size_t i = 0; i < v.Size(); ++i) {
                     r.episode.removals.push_back({-1, v[i]["container"].AsNonNegativeInt32()});
                     r.removed_types.push_back(v[i]["type"].AsString());
                   }
                 }});
    f.push_back(Probabilities("calibration.p", [](auto& r) -> auto& { return r.calibration_p; }));
    f.push_back(Probabilities("calibration.p_one", [](auto& r) -> auto& { return r.calibration_p_one; }));
    f.push_back(Probabilities("calibration.p_task", [](auto& r) -> auto& { return r.calibration_p_task; }));
    f.push_back({"calibration.in", [](const TrialRecord& r) { return nlohmann::json(r.calibration_in); },
                 [](const JsonField& v, TrialRecord& r) {
                   v.ExpectArray();
                   for (size_t i = 0; i < v.Size(); ++i) {
                     const int64_t y = v[i].AsNonNegativeInt();
                     if (y > 1) v[i].Fail("expected 0 or 1");
                     r.calibration_in.push_back(static_cast<int>(y));
                   }
                 }});
    f.push_back(Count("learning.prior_containers", [](auto& r) -> auto& { return r.prior_containers; }));
    f.push_back({"learning.learnt_containers",
                 [](const TrialRecord& r) {
                   nlohmann::json list = nlohmann::json::array();
                   for (const auto& counts : r.learnt_containers) {
                     nlohmann::json c = nlohmann::json::object();
                     for (const auto& [type, n] : counts) c[type] = std::lround(n);  // objects seen: whole numbers
                     list.push_back(std::move(c));
                   }
                   return list;
                 },
                 [](const JsonField& v, TrialRecord& r) {
                   v.ExpectArray();
                   for (size_t i = 0; i < v.Size(); ++i) {
                     std::map<std::string, double> counts;
                     for (const auto& [type, n] : Counts(v[i])) counts[type] = n;
                     if (counts.empty()) v[i].Fail("a learnt container with nothing in it");
                     r.learnt_containers.push_back(std::move(counts));
                   }
                 }});
    f.push_back({"timing.planning_ms",
                 [](const TrialRecord& r) {
                   std::vector<double> ms;
                   for (double v : r.episode.planning_ms) ms.push_back(Round(v, 1e3));
                   return nlohmann::json(ms);
                 },
                 [](const JsonField& v, TrialRecord& r) { r.episode.planning_ms = v.AsFiniteDoubles(0); }});
    // Derived keys must agree with what they are derived from (a hand-edited record would mislead the report).
    f.push_back(Derived("found", [](const TrialRecord& r) { return r.found(); }, "status"));
    f.push_back(Derived("items_moved", [](const TrialRecord& r) { return r.items_moved(); }, "removals"));
    f.push_back(Derived("decisions", [](const TrialRecord& r) { return r.decisions(); }, "timing.planning_ms"));
    // For people and scripts only, not read back (the record recomputes them). The total is of the unrounded times,
    // so it could not be checked against the rounded ones written beside it.
    f.push_back(WrittenOnly("containers_visited", [](const TrialRecord& r) { return r.containers_visited(); }));
    f.push_back(WrittenOnly("timing.planning_ms_total", [](const TrialRecord& r) { return Round(r.planning_ms_total(), 1e3); }));
    return f;
  }();
  return kFields;
}

// The parts of a dotted key: "timing.planning_ms" -> {"timing", "planning_ms"}.
std::pair<std::string, std::string> Split(const std::string& key) {
  const size_t dot = key.find('.');
  return dot == std::string::npos ? std::pair{key, std::string()} : std::pair{key.substr(0, dot), key.substr(dot + 1)};
}

}  // namespace

int TrialRecord::containers_visited() const {
  std::set<int> visited;
  for (const EpisodeResult::Removal& r : episode.removals) visited.insert(r.container);
  return static_cast<int>(visited.size());
}

double TrialRecord::planning_ms_total() const {
  double total = 0.0;
  for (double ms : episode.planning_ms) total += ms;
  return total;
}

nlohmann::json TrialRecord::ToJson() const {
  nlohmann::json json = nlohmann::json::object();
  for (const Field& field : Fields()) {
    const auto [outer, inner] = Split(field.key);
    if (inner.empty()) {
      json[outer] = field.write(*this);
    } else {
      json[outer][inner] = field.write(*this);
    }
  }
  return json;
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
  const auto at = [&](const std::string& key) {
    const auto [outer, inner] = Split(key);
    return inner.empty() ? root[outer] : root[outer][inner];
  };
  for (const Field& f : Fields()) {
    if (!f.derived) f.read(at(f.key), r);
  }
  if (r.calibration_p.size() != r.calibration_in.size()) root["calibration"].Fail("p and in differ in length");
  if (r.calibration_p_one.size() != r.calibration_in.size()) root["calibration"].Fail("p_one and in differ in length");
  if (r.calibration_p_task.size() != r.calibration_in.size()) root["calibration"].Fail("p_task and in differ in length");
  for (const Field& f : Fields()) {
    if (f.derived && f.read) f.read(at(f.key), r);
  }
  if (r.episode.arm_refused_objects > r.episode.refusals) {
    root["arm_refused_objects"].Fail("more objects refused than refusals");
  }
  return r;
}

}  // namespace rummage
