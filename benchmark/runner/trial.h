// One trial: a domain, a target and a policy, run as one episode (planners/episode.h) until the target is seen (or
// the removal budget runs out), recorded as a TrialRecord.
#pragma once

#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial_record.h"
#include "env/kitchen_domains.h"
#include "inference/composition_prior.h"
#include "planners/episode_observer.h"
#include "planners/policy_registry.h"

namespace rummage {

struct TrialKey {
  int domain = 0;
  int target = 0;  // index into Suite::targets
  int policy = 0;  // index into Suite::policies
  // Position in the suite's trial order (domain-major, so a partial run covers every policy evenly).
  size_t Index(const Suite& suite) const;
  static TrialKey FromIndex(const Suite& suite, size_t index);
};

// The prior a trial searches with, and what it was fitted to.
struct TrialPrior {
  const CompositionPrior* prior = nullptr;
  int training_containers = 0;  // how many containers it was fitted to
  bool learns = false;          // a learning sequence's: the trial records the containers it leaves fully known
};

// Everything trials share read-only: the suite, its generator and the priors fitted once from its training
// containers (one per training size the policies ask for).
struct SuiteSetup {
  const Suite& suite;
  const PolicyRegistry& registry;
  KitchenDomainGenerator generator;
  CompositionPrior prior;  // fitted to the generator block's training_containers (environments, audits)

  SuiteSetup(const Suite& suite, const PolicyRegistry& registry);
  // The first `count` generated training containers (a prefix of any longer list).
  std::vector<TypeCounts> TrainingContainers(int count) const;
  // Fits the suite's prior (its prior_fit options) to these containers; source names them in errors.
  CompositionPrior Fit(const std::vector<TypeCounts>& containers, const std::string& source) const;
  // A fixed-prior policy's prior: fitted once to its training containers.
  TrialPrior FixedPrior(int policy) const;
  uint64_t TrialSeed(const TrialKey& key) const;
  // The world's own seed (e.g. a noisy detector): the same for every policy of a (domain, target), so policies
  // meet the same noise, and a stream apart from the policy's.
  uint64_t WorldSeed(const TrialKey& key) const;

  // Which redraw of (domain, target) hides the target from the world's view at the start. The first trial of a
  // (domain, target) to ask gets `search` set and must fulfil it (a value, or the exception that ended the search);
  // every trial, that one included, reads the answer from `answer`, so trials of the other policies, running on
  // other threads at the same time, wait for the one search instead of repeating it.
  struct HiddenAttemptSlot {
    std::shared_ptr<std::promise<uint64_t>> search;  // non-null for the one trial that searches
    std::shared_future<uint64_t> answer;
  };
  HiddenAttemptSlot ClaimHiddenAttempt(int domain, int target) const;

 private:
  std::map<int, CompositionPrior> fixed_priors_;  // by training container count
  mutable std::mutex hidden_mutex_;
  mutable std::map<std::pair<int, int>, std::shared_future<uint64_t>> hidden_attempts_;
};

// Makes the observer of one trial's episode (e.g. a video recorder) once its world is built, or nullptr to leave
// the trial unwatched. Observers change nothing in the record.
using TrialObserverFactory =
    std::function<std::unique_ptr<EpisodeObserver>(const TrialKey& key, World& world, const Domain& domain)>;

// A trial's domain and the world built on it (the world refers to the domain, so both live on the heap).
struct TrialWorld {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<World> world;
  uint64_t redraws = 0;  // how many generated domains were passed over because a target was in view
};

// The domain and world of (key.domain, key.target) as RunTrial builds them, the redraws that hide the target
// included, Reset to WorldSeed(key). key.policy is not read.
TrialWorld BuildTrialWorld(const SuiteSetup& setup, const TrialKey& key);

// The world of the last (domain, target) a thread ran, kept so that the group's next trial (another policy) resets
// it instead of generating the domain and building its world again (for MuJoCo: compiling the scene, making the
// renderer). One per worker thread, used within one run of one SuiteSetup.
class TrialWorldCache {
 public:
  TrialWorldCache();
  ~TrialWorldCache();
  TrialWorldCache(const TrialWorldCache&) = delete;
  TrialWorldCache& operator=(const TrialWorldCache&) = delete;

 private:
  friend TrialRecord RunTrial(const SuiteSetup&, const TrialKey&, const TrialObserverFactory&, TrialWorldCache*,
                              const TrialPrior*);
  int domain_ = -1, target_ = -1;
  std::unique_ptr<TrialWorld> world_;
};

// Runs one trial; observe (may be empty) is asked for an observer. With a cache, a world built for the same
// (domain, target) is reset and reused: the record is the same either way. prior: the policy's fixed prior when
// null (a learning sequence hands in its refitted one).
TrialRecord RunTrial(const SuiteSetup& setup, const TrialKey& key, const TrialObserverFactory& observe = {},
                     TrialWorldCache* cache = nullptr, const TrialPrior* prior = nullptr);

}  // namespace rummage
