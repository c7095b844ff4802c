// The search-policy interface. A policy is a small class with one entry point, Choose(), called at every decision
// with what the searcher knows; it returns the next action. Built-in policies and plugins implement it alike.
#pragma once

#include <string>
#include <vector>

#include "core/random.h"
#include "env/domain.h"
#include "env/world.h"
#include "inference/posterior_sampler.h"
#include "planners/search_belief.h"

namespace rummage {

struct SearchContext {
  const World& world;      // container geometry, removable objects, action costs; never the hidden truth
  SearchBelief& belief;    // what has been seen, and the model's estimates per container
  int target_type;
  Rng& rng;                // the trial's seeded generator
  const Domain* truth = nullptr;  // the true contents, given only to policies that need_ground_truth()
  std::string last_error;  // why the previous action was refused, if it was
};

class Policy {
 public:
  virtual ~Policy() = default;
  // Called once per trial, after the initial looks.
  virtual void Reset(SearchContext& /*context*/) {}
  // The next action: usually Action::Remove of a removable object.
  virtual Action Choose(SearchContext& context) = 0;
  // The model's P(target in the unobserved space of c) for every container, recorded for calibration at each
  // decision; empty if the policy has no such model.
  virtual std::vector<double> Predictions(SearchContext& /*context*/) { return {}; }
  virtual bool needs_ground_truth() const { return false; }
  // How the searcher's belief samples the posterior for this policy.
  virtual PosteriorOptions posterior_options() const {
    PosteriorOptions options;
    options.num_samples = 300;
    options.burn_in = 50;
    options.compute_ess = false;
    return options;
  }
};

}  // namespace rummage
