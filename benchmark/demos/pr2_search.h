// The paper's PR2 demonstration (Sec. V, Figs. 6 and 7), run for real: four cupboards N, S, E and W around the PR2
// in the MuJoCo world (the ring layout), the robot looking with its head camera and taking objects out with its arm,
// a search policy (Sim+Geom by default) choosing every removal from the model's P(target in c). Nothing is scripted
// but the scene: which object is moved, and when the cup is found, is the policy's and the world's doing.
//
// The demo file (models/demos/pr2-search/demo.json) names the catalog, the training containers the prior is fitted
// to, the domain, the policy and its parameters, the seed, and the world's "mujoco" block (a suite's, see
// docs/formats.md). After the first looks and after every removal the demo records, for every cupboard, the
// model's P(target in c) (what the policy decided on) and P(the one target is in c): the same numbers normalised
// under the knowledge that there is exactly one target, p_c / (1 - p_c) over their sum, so that evidence against one
// cupboard raises the others (the paper's Fig. 6 bars read this way: "the probability in N drops, and S becomes
// more likely").
#pragma once

#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/domain.h"
#include "env/world.h"
#include "inference/catalog.h"
#include "inference/composition_prior.h"
#include "planners/episode.h"
#include "planners/policy_registry.h"

namespace rummage {

struct Pr2SearchStep {
  std::string what;                // "first looks" or "remove <type> from <cupboard>"
  int container = -1;              // the removal's cupboard; -1 for the first looks
  std::vector<std::string> seen;   // types newly seen in that step, in id order
  bool target_seen = false;        // the target came into view in this step
  std::vector<double> p_target;    // by cupboard: the model's P(target in c); 1 where the target was seen
  std::vector<double> p_the_one;   // by cupboard: P(the one target is in c)
  double motion_s = 0.0;           // seconds the robot moved in the step (the first looks: all of them)
};

struct Pr2SearchResult {
  std::vector<std::string> cupboards;  // the containers' names
  std::string target;
  std::vector<Pr2SearchStep> steps;
  EpisodeResult episode;
};

struct Pr2SearchHooks {
  // Called once the world is built and reset, before the episode: the observer that also watches it (e.g. a video
  // recorder filming the world), or null. The world, domain and catalog live until RunPr2Search returns.
  std::function<EpisodeObserver*(World& world, const Domain& domain, const Catalog& catalog)> observe;
  // Called with every row as soon as its probabilities are known (after the first looks, after each removal).
  std::function<void(const Pr2SearchResult& so_far, const Pr2SearchStep& row)> on_row;
};

// A demo file read and checked, before any world is built: everything but the "mujoco" block, which the MuJoCo
// world's factory reads. Throws InputError naming the file and field.
struct Pr2SearchSetup {
  std::string catalog_path, training_path, domain_path;
  Catalog catalog;
  Domain domain;
  std::optional<CompositionPrior> prior;  // always set
  std::string policy_name;
  PolicyParams policy_params;
  uint64_t seed = 2013;
  nlohmann::json mujoco;  // the world block, as written
};
Pr2SearchSetup ReadPr2Search(const std::string& demo_file);

// Runs the demo file's search. An EglContext must be current on the calling thread. Deterministic in the demo
// file's seed. Throws InputError naming the file and field for a bad demo file or anything it names.
Pr2SearchResult RunPr2Search(const std::string& demo_file, const Pr2SearchHooks& hooks = {});

// How the run departs from the paper's narrative, one line each; empty when it follows it:
// (a) after the first looks N and S are the likeliest, N more so; (b) removing from N reveals a red object, N's
// P(target) falls and S becomes the likeliest; (c) a removal from S leaves no room for the target there: P = 0;
// (d) the next removal is from N again and reveals the target; three removals in all.
std::vector<std::string> NarrativeDepartures(const Pr2SearchResult& result);

// One row per step and cupboard: step, what, cupboard, p_target, p_the_one, seen, target_seen, motion_s.
std::string Pr2SearchCsv(const Pr2SearchResult& result);
nlohmann::json Pr2SearchJson(const Pr2SearchResult& result);

}  // namespace rummage
