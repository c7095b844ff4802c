// The search-policy interface. A policy is a small class with one entry point, Choose(), called at every decision
// with what the searcher knows; it returns a Decision: the next action, or an explicit give-up, and optionally its
// per-container P(target in c), which the runner records for calibration without asking again (so recording
// changes nothing). Built-in policies and plugins implement it alike.
//
// Lifetime and threads: the runner makes a fresh policy, from its registered factory, for every trial, and calls
// Reset once and then Choose until the trial ends, all on one thread. Trials run on several threads at once
// (bench run --threads), so a factory may be called concurrently from several threads: it must be thread-safe,
// and policies must not share mutable state without locking it.
//
// What a policy may take out: SearchContext::RemovableObjects(c) lists, in ascending id order, the objects of c
// that the searcher has seen, that are not removed, that no *seen* object stands in front of, and that were not
// refused since the last action carried out. Ids are the world's object ids; an unseen id is refused as not_seen
// whether or not it exists (Domain::RemovalRefusal). The built-in policies choose a container by their own rule
// and then take its removable object with the largest front face (width x height as seen), the lower id on a tie
// (LargestFrontObject, planners/policies/policy_helpers.h).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/random.h"
#include "env/domain.h"
#include "env/world.h"
#include "inference/posterior_sampler.h"
#include "planners/search_belief.h"

namespace rummage {

struct SearchContext {
  SearchContext(const World& world_, SearchBelief& belief_, int target_type_, Rng& rng_, const Domain* truth_ = nullptr)
      : world(world_), belief(belief_), target_type(target_type_), rng(rng_), truth(truth_) {}

  const World& world;      // container geometry, removable objects, action costs; never the hidden truth
  SearchBelief& belief;    // what has been seen, and the model's estimates per container
  int target_type;
  Rng& rng;                // the trial's seeded generator
  const Domain* truth = nullptr;  // the true contents, given only to policies whose needs_ground_truth() is true
  // Wall-clock seconds a decision should take at most (a budget for lookahead or planning; the runner measures,
  // it does not interrupt).
  double planning_budget_s = std::numeric_limits<double>::infinity();
  // The world's answer to the previous decision if it refused it (Refusal::kNone otherwise), and every object
  // whose removal was refused since the world last carried out an action.
  Refusal last_refusal = Refusal::kNone;
  std::string last_error;
  std::vector<int> refused_objects;

  // What the policy may try to take out of container c: the world's removable objects less the refused ones.
  std::vector<int> RemovableObjects(int container) const;
};

struct Decision {
  enum class Status {
    kAct,     // carry out `action`
    kGiveUp,  // nothing left worth trying
  };
  Status status = Status::kAct;
  Action action;
  std::string reason;  // why it gave up, for the record
  // The policy's P(target in the unobserved space of c) for every container, or empty if it has no such model.
  std::vector<double> p_target;
  // Optionally, P(the one target is in c): the same belief conditioned on the domain hiding exactly one target, for
  // a policy whose model is joint over containers. Left empty, the runner derives it from p_target
  // (ProbabilityOfTheOneTarget), which is exact for a model whose containers are independent, as the paper's is.
  std::vector<double> p_the_one;

  static Decision Act(const Action& action, std::vector<double> p_target = {}) {
    return {Status::kAct, action, "", std::move(p_target), {}};
  }
  static Decision GiveUp(std::string reason, std::vector<double> p_target = {}) {
    return {Status::kGiveUp, Action{}, std::move(reason), std::move(p_target), {}};
  }
};

// P(the one target is in c) from independent per-container P(target in c): P(c holds a target and no other
// container does), normalised: p_c / (1 - p_c) over the sum of those odds. A container with p_c = 1 (a target
// seen there) takes all of it (the first such). All zeros when every p_c is 0: there is no one target to condition
// on. Empty in, empty out.
std::vector<double> ProbabilityOfTheOneTarget(const std::vector<double>& p_target);

// P(a target is in c | some container holds one) from independent per-container P(target in c): the search task's
// own statement (a target is hidden somewhere; there may be more than one), p_c / (1 - prod_k (1 - p_k)). Each is at
// most 1 and they sum to 1 or more (to 1 exactly when no two containers can both hold one). All zeros when every
// p_c is 0. Empty in, empty out.
std::vector<double> ProbabilityGivenSomeTarget(const std::vector<double>& p_target);
// P(some container holds a target), 1 - prod_c (1 - p_c): what ProbabilityGivenSomeTarget divides by.
double ProbabilityOfSomeTarget(const std::vector<double>& p_target);

class Policy {
 public:
  virtual ~Policy() = default;
  // Called once per trial, after the initial looks.
  virtual void Reset(SearchContext& /*context*/) {}
  // The next decision: usually Decision::Act(Action::Remove(o)) for an object of context.RemovableObjects(c).
  virtual Decision Choose(SearchContext& context) = 0;
  virtual bool needs_ground_truth() const { return false; }
  // How the searcher's belief samples the posterior for this policy.
  virtual PosteriorOptions posterior_options() const { return DefaultPosteriorOptions(); }
  // 300 samples after 50 of burn-in, no effective sample size: what a policy's belief uses unless it says otherwise.
  static PosteriorOptions DefaultPosteriorOptions() {
    PosteriorOptions options;
    options.num_samples = 300;
    options.burn_in = 50;
    options.compute_ess = false;
    return options;
  }
};

}  // namespace rummage
