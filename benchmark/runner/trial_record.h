// The record of one trial, one line of trials.jsonl: the one place its fields are named (docs/formats.md, "Trial
// records"). The results store, resume, the report and the plot script read it through this struct (the script
// checks schema_version and the fields it needs). Everything but wall-clock times is deterministic; times are under
// "timing", so records compare equal across runs and thread counts once "timing" is dropped.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planners/episode.h"

namespace rummage {

struct TrialRecord {
  static constexpr int kSchemaVersion = 4;  // 3: motion_s and timing.arm_planning_s; 4: arm_refused_objects

  size_t trial = 0;               // index in the suite's trial order
  std::string policy, policy_label;
  std::string target, target_label;
  int domain = 0;
  uint64_t seed = 0;
  EpisodeStatus status = EpisodeStatus::kNotRun;  // as EpisodeResult: nothing reads as found until it was
  std::string status_detail;
  int looks = 0;
  double cost = 0.0;
  int decisions = 0;
  int refusals = 0;
  std::map<std::string, int> refusals_by_kind;
  int arm_refused_objects = 0;  // EpisodeResult::arm_refused_objects
  double max_disturbance_m = 0.0;
  double sim_time = 0.0;
  double motion_s = 0.0;        // seconds the robot moved (worlds whose robot moves; 0 elsewhere)
  double arm_planning_s = 0.0;  // wall-clock seconds of arm motion planning (timing)
  std::map<std::string, int> physics_warnings;
  uint64_t domain_redraws = 0;  // generated domains passed over because a target was in view at the start
  struct Removal {
    int container = -1;
    std::string type;  // the object's true type
  };
  std::vector<Removal> removals;
  // At every decision, per container: the policy's P(target in c) and whether a target really was hidden there.
  std::vector<double> calibration_p;
  std::vector<int> calibration_in;
  std::vector<double> planning_ms;  // per decision (timing)

  bool found() const { return status == EpisodeStatus::kFound; }
  int items_moved() const { return static_cast<int>(removals.size()); }
  int containers_visited() const;
  double planning_ms_total() const;

  nlohmann::json ToJson() const;
  // Throws InputError(source, field + ".<name>", ...) on a missing or mistyped field or another schema version.
  static TrialRecord FromJson(const nlohmann::json& json, const std::string& source, const std::string& field);
};

}  // namespace rummage
