// One trial of a suite as an environment driven from outside, with Gymnasium's conventions (reset(seed) / step):
// the Python module's Env (python/) is this class with numpy arrays around it. The agent is the policy: a step is
// a decision handed to the episode (planners/episode.h), which does everything RunEpisode does around a policy.
//
// Actions are indices: [0, max_objects) take out object a, [max_objects, max_objects + containers) look into
// container a - max_objects. max_objects is the suite's bound on objects in any of its domains (not this domain's
// count, which would tell how many objects hide). Observations hold what the searcher knows, never the truth.
#pragma once

#include <array>
#include <functional>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "planners/episode.h"

namespace rummage {

// One entry of a suite's frozen evaluation set: a (domain, target) with the seeds a trial of it starts from.
struct EvalTrial {
  int index = 0;   // domain * targets + target
  int domain = 0;
  int target = 0;  // index into Suite::targets
  std::string target_name, target_label;
  uint64_t world_seed = 0;  // SuiteSetup::WorldSeed
  uint64_t seed = 0;        // the searcher's generator: SuiteSetup::TrialSeed of the suite's first policy
};
// Every (domain, target) of the suite, domain-major: what every policy is evaluated on.
std::vector<EvalTrial> EvalSet(const SuiteSetup& setup);

// What the searcher knows after a step (arrays flattened in C order).
struct EnvObservation {
  std::vector<double> p_target;          // [containers] the model's P(target in the unobserved space of c)
  std::vector<uint8_t> object_seen;      // [max_objects] seen (removed ones too)
  std::vector<uint8_t> object_removed;   // [max_objects]
  std::vector<int32_t> object_type;      // [max_objects] catalog index, -1 unseen
  std::vector<int32_t> object_container; // [max_objects] -1 unseen
  std::vector<double> object_box;        // [max_objects, 6] min xyz, max xyz in the container frame; 0 unseen
  std::vector<uint8_t> unobserved;       // [containers, gx, gy, gz] unknown cells; false beyond a container's grid
};

struct EnvStepResult {
  double reward = 0.0;      // minus the step's cost (items, or seconds where the cost model says so)
  bool terminated = false;  // the episode ended for any reason but the removal budget (status says which)
  bool truncated = false;   // max_removals reached
  bool refused = false;
  Refusal refusal = Refusal::kNone;
  std::string refusal_text;
  StepInfo info;            // the world's step info (a refused step's too)
};

class TrialEnv {
 public:
  // The suite must outlive the environment. trial: a fixed index of EvalSet (Reset's seed then seeds only the
  // world's noise and the searcher's generator); nullopt: Reset(seed) runs trial seed mod the set's size, and
  // Reset() without a seed the next trial in order. Throws InputError for a trial outside the set or a prior
  // that cannot be fitted.
  TrialEnv(const Suite& suite, const PolicyRegistry& registry, std::optional<int> trial,
           PosteriorOptions posterior = Policy::DefaultPosteriorOptions());
  ~TrialEnv();

  int num_containers() const { return static_cast<int>(setup_.generator.containers().size()); }
  int max_objects() const { return max_objects_; }
  int num_actions() const { return max_objects_ + num_containers(); }
  int num_types() const { return static_cast<int>(suite_.catalog.types().size()); }
  std::array<int, 3> grid_shape() const { return grid_; }  // the largest container's cells per axis
  double max_extent() const { return extent_; }  // the largest interior dimension of any container, metres
  const std::vector<EvalTrial>& eval_set() const { return eval_set_; }
  const Suite& suite() const { return suite_; }

  // Starts an episode (the initial looks made). seed: see the constructor.
  void Reset(std::optional<uint64_t> seed = std::nullopt);
  // Starts an episode of this index of the evaluation set (an environment without a fixed trial), as the suite's
  // runner starts it.
  void ResetTo(int trial);
  // Throws std::invalid_argument for an action outside [0, num_actions()), std::logic_error before Reset or after
  // the episode ended.
  EnvStepResult Step(int action);
  // Watches the next episode (a video recorder, benchmark/video/trial_videos.h FilmEpisode): make is called with
  // its world and domain when it starts, and the observer lives until the episode after it starts, or the
  // environment goes.
  using ObserverMaker = std::function<std::unique_ptr<EpisodeObserver>(World& world, const Domain& domain)>;
  void ObserveNextEpisode(ObserverMaker make) { observer_maker_ = std::move(make); }
  // Which actions the world would accept now: removals of context().RemovableObjects(c), looks at every container.
  std::vector<uint8_t> ActionMask() const;
  EnvObservation Observe();

  bool started() const { return episode_ != nullptr; }
  bool done() const { return episode_ != nullptr && episode_->done(); }
  const EvalTrial& trial() const;  // of the current episode
  std::optional<int> fixed_trial() const { return fixed_trial_; }
  const EpisodeResult& result() const;
  SearchContext& context();
  World& world();
  const Domain& domain() const;  // the truth, for tests and videos; never for an agent
  // Converts an Action to its index and back (objects past max_objects have none: -1).
  int ActionIndex(const Action& action) const;
  Action ActionAt(int index) const;

 private:
  void Require(bool started_only) const;
  void Start(int index, std::optional<uint64_t> seed);
  const Suite& suite_;
  SuiteSetup setup_;
  PosteriorOptions posterior_;
  std::optional<int> fixed_trial_;
  std::vector<EvalTrial> eval_set_;
  int max_objects_ = 0;
  std::array<int, 3> grid_{};
  double extent_ = 0.0;
  int current_ = -1, next_ = 0;  // indices of the evaluation set
  std::unique_ptr<TrialWorld> world_;
  std::unique_ptr<SearchTask> task_;
  std::unique_ptr<SearchBelief> belief_;
  std::unique_ptr<Rng> rng_;
  EpisodeOptions options_;
  ObserverMaker observer_maker_;
  std::unique_ptr<EpisodeObserver> observer_;  // declared before episode_: the episode goes first
  std::unique_ptr<Episode> episode_;
  // The last observation's arrays, kept between steps: a step changes the grid of the containers its observation
  // names (and the removed object's) and nothing else, so only those are converted again (dirty_).
  EnvObservation kept_;
  std::vector<bool> dirty_;
  void MarkDirty(const Action& action, const StepResult& step);
};

}  // namespace rummage
