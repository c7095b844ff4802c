// One episode loop for the runner, the demos and the tests: look into every container, then let the policy decide
// and the world act until the task reports the target, the removal budget runs out, or the policy gives up.
#pragma once

#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/option_problem.h"
#include "core/random.h"
#include "env/search_task.h"
#include "env/world.h"
#include "planners/episode_observer.h"
#include "planners/policy.h"
#include "planners/search_belief.h"

namespace rummage {

enum class EpisodeStatus {
  kNotRun,           // nobody ran the episode: what a result starts as, so an unfilled one never reads as found
  kFound,            // the target was reported and is real
  kFalseDetection,   // a noisy detector reported a target that is not one
  kBudget,           // max_removals reached
  kGaveUp,           // the policy had nothing left to try
  kStalled,          // kMaxEmptyLooks looks in a row showed nothing new
  kPolicyError,      // kMaxRefusals actions refused
  kPolicyFailure,    // the policy threw
  kPhysicsUnstable,  // the simulation diverged; the trial's numbers are void
};
// The trial record's spellings.
constexpr EnumName<EpisodeStatus> kEpisodeStatusNames[] = {
    {EpisodeStatus::kNotRun, "not_run"},
    {EpisodeStatus::kFound, "found"},
    {EpisodeStatus::kFalseDetection, "false_detection"},
    {EpisodeStatus::kBudget, "budget"},
    {EpisodeStatus::kGaveUp, "gave_up"},
    {EpisodeStatus::kStalled, "stalled"},
    {EpisodeStatus::kPolicyError, "policy_error"},
    {EpisodeStatus::kPolicyFailure, "policy_failure"},
    {EpisodeStatus::kPhysicsUnstable, "physics_unstable"}};
const char* EpisodeStatusName(EpisodeStatus status);
// false for an unknown name.
bool ParseEpisodeStatus(const std::string& name, EpisodeStatus* status);

struct EpisodeOptions {
  int max_removals = 200;  // >= 1
  double planning_budget_s = std::numeric_limits<double>::infinity();  // per decision, > 0; see SearchContext
  const Domain* ground_truth = nullptr;  // handed to policies whose needs_ground_truth() is true, never to others
  std::optional<OptionProblem> Problem() const;  // the first bad field ("max_removals", "planning_budget_s")
};

struct EpisodeResult {
  EpisodeStatus status = EpisodeStatus::kNotRun;  // RunEpisode sets it on every way out
  std::string detail;  // why it ended, for people (the give-up reason, the refusal, the exception)
  struct Removal {
    int object = -1;
    int container = -1;
  };
  std::vector<Removal> removals;  // in order
  int looks = 0;
  double cost = 0.0;
  int refusals = 0;
  std::map<std::string, int> refusals_by_kind;  // RefusalName -> count
  // Objects whose removal the arm refused (IsArmFailure) and that were still not removed at the end: a refused
  // removal is often asked for again after the next one, so refusals count attempts, and this counts objects.
  int arm_refused_objects = 0;
  double max_disturbance_m = 0.0;
  double sim_time = 0.0;  // simulated seconds at the end (0 in worlds without time)
  double motion_s = 0.0;  // seconds the robot moved, summed over the steps carried out (StepInfo::motion_s)
  double arm_planning_s = 0.0;  // wall-clock arm planning, summed over every step, refused ones included
  std::map<std::string, int> physics_warnings;
  std::vector<double> planning_ms;  // wall-clock per decision (the policy's Choose only)
};

// Stop an episode whose policy keeps asking for refused actions (kMaxRefusals in a row), or keeps looking without
// seeing anything new.
//
// What refusals cost: nothing (no item moved, no cost charged), and they count toward no budget; each is recorded
// (refusals, refusals_by_kind). That is honest because a refusal tells the searcher nothing it has not seen: every
// unseen id is refused alike (not_seen, the same words, Domain::RemovalRefusal) and costs infinity alike
// (World::ActionCost). Only the physical refusals say something new (blocked by an object in front; an arm that
// cannot reach), and a real robot learns those by trying too. An episode still ends: at most kMaxRefusals - 1
// refusals come between two actions carried out, and each of those counts toward max_removals or kMaxEmptyLooks
// (or reveals something new, which is finite).
constexpr int kMaxRefusals = 20, kMaxEmptyLooks = 10;

// One episode taken a decision at a time, for loops that are not a Policy's (Python's env.step, a person). It does
// what RunEpisode does around the policy: the initial looks, taking each step into the belief and the result, the
// refusal bookkeeping, and every way an episode ends. RunEpisode is this plus a policy's Reset and Choose.
//
// The world must be freshly Reset and the belief new; all references must outlive the episode. observer may be
// nullptr. The constructor makes the initial looks (one per container); observers see OnEpisodeStart first.
class Episode {
 public:
  // give_truth: hand options.ground_truth to the context (a policy's needs_ground_truth()).
  Episode(World& world, SearchBelief& belief, const SearchTask& task, Rng& rng, const EpisodeOptions& options,
          bool give_truth, EpisodeObserver* observer);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // What a decision is made on (belief, removable objects, costs, the last refusal).
  SearchContext& context() { return context_; }
  bool done() const { return done_; }
  // Carries out the decision (observers see OnDecision, then OnStep); planning_ms, if not negative, is recorded
  // as the decision's planning time. A give-up first looks again where a noisy detector last missed something in
  // view (at most kMaxEmptyLooks times), else ends the episode. Returns the world's step (a refused one included),
  // or nullptr when nothing was stepped (the give-up accepted, or the episode already over).
  const StepResult* Apply(const Decision& decision, double planning_ms = -1.0);
  // Ends the episode as kPolicyFailure with what the policy threw.
  void FailPolicy(const std::string& what);
  // The result so far (arm_refused_objects is counted at the end); once done(), final (the result observers were
  // shown at OnEpisodeEnd). When the first looks end the episode, OnEpisodeEnd comes from the constructor, before
  // RunEpisode calls the policy's Reset.
  const EpisodeResult& result() const { return result_; }

 private:
  void TakeIn(const Action& action, const StepResult& step, int container);
  void Look(int container);
  void End(EpisodeStatus status, std::string detail = "");
  void CheckEnd();

  World& world_;
  SearchBelief& belief_;
  const SearchTask& task_;
  const EpisodeOptions options_;
  EpisodeObserver silent_;
  EpisodeObserver& watch_;
  SearchContext context_;
  EpisodeResult result_;
  StepResult last_step_;
  bool done_ = false, reported_ = false, real_ = false, unstable_ = false;
  // Per container: whether its latest look missed something in view (a noisy detector); looking again may catch it.
  std::vector<int> missed_;
  int empty_looks_ = 0, relooks_ = 0, refused_in_a_row_ = 0;
  std::set<int> arm_refused_;
};

// The world must be freshly Reset and the belief new. observer may be nullptr. A policy that throws ends its episode
// as kPolicyFailure; only bad options (InputError naming "episode options" and the field) and what the world throws
// leave RunEpisode.
EpisodeResult RunEpisode(World& world, Policy& policy, SearchBelief& belief, const SearchTask& task, Rng& rng,
                         const EpisodeOptions& options, EpisodeObserver* observer = nullptr);

}  // namespace rummage
