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
  // 3: motion_s and timing.arm_planning_s; 4: arm_refused_objects; 5: calibration.p_one; 6: learning, calibration.p_task
  static constexpr int kSchemaVersion = 6;

  size_t trial = 0;               // index in the suite's trial order
  std::string policy, policy_label;
  std::string target, target_label;
  int domain = 0;
  uint64_t seed = 0;
  // The episode's result as RunEpisode returned it: it starts as not_run, so nothing reads as found until it ran.
  // Read back from a file, its removals have no object ids (a record names each removal's container and type).
  EpisodeResult episode;
  std::vector<std::string> removed_types;  // by removal (episode.removals' order): the object's true type
  uint64_t domain_redraws = 0;  // generated domains passed over because a target was in view at the start
  // At every decision, per container: the policy's P(target in c), its P(the one target is in c), its P(target in
  // c | some container hides one) (the task's statement, ProbabilityGivenSomeTarget), and whether a target really
  // was hidden there.
  std::vector<double> calibration_p, calibration_p_one, calibration_p_task;
  std::vector<int> calibration_in;
  // The prior the trial searched with was fitted to this many containers; in a learning sequence, the containers the
  // trial teaches (type name -> count; benchmark/runner/prior_learning.h LearntContainers), which the sequence's next
  // trial learns from (empty otherwise).
  int prior_containers = 0;
  std::vector<std::map<std::string, double>> learnt_containers;

  bool found() const { return episode.status == EpisodeStatus::kFound; }
  int items_moved() const { return static_cast<int>(episode.removals.size()); }
  int decisions() const { return static_cast<int>(episode.planning_ms.size()); }
  int containers_visited() const;
  double planning_ms_total() const;

  // Written and read from one list of the record's keys (trial_record.cc), so a field is named once.
  nlohmann::json ToJson() const;
  // Throws InputError(source, field + ".<name>", ...) on a missing or mistyped field or another schema version.
  static TrialRecord FromJson(const nlohmann::json& json, const std::string& source, const std::string& field);
};

}  // namespace rummage
