#include "benchmark/runner/trial.h"

#include <algorithm>

#include "benchmark/runner/prior_learning.h"
#include "core/error.h"
#include "planners/episode.h"
#include "planners/search_belief.h"

namespace rummage {

namespace {

std::vector<std::string> TypeNames(const Catalog& catalog) {
  std::vector<std::string> names;
  for (const ObjectType& t : catalog.types()) names.push_back(t.name);
  return names;
}

// The generator hides targets under the shelf world's front-layer model, so there the first draw always holds. In a
// rendered world a target can still be in view at the start (over shorter objects, from a raised viewpoint), which
// would make the search trivial: domains are redrawn (from further, deterministic indices) until no target is in
// view of the first looks (judged on the truth, not through a noisy detector). Looking down into stacked shelves
// shows most targets: mujoco-paper-shelves needs over 30 draws on some domains (each a view-only world, ~0.1 s).
constexpr uint64_t kMaxHiddenAttempts = 300;

bool TargetInView(World& world, const Domain& domain, int target) {
  for (int c = 0; c < world.num_containers(); ++c) {
    for (int id : world.ObjectsInView(c)) {
      if (domain.objects[static_cast<size_t>(id)].type == target) return true;
    }
  }
  return false;
}

TrialWorld MakeTrialWorld(const SuiteSetup& setup, const TrialKey& key, int target, uint64_t seed) {
  const Suite& suite = setup.suite;
  const auto draw = [&](uint64_t attempt) {
    return setup.generator.Generate(suite.seed, static_cast<uint64_t>(key.domain) + (attempt << 32), target);
  };
  const auto build = [&](Domain domain, uint64_t attempt) {
    TrialWorld trial;
    trial.domain = std::make_unique<Domain>(std::move(domain));
    trial.world = suite.world->Create(*trial.domain);
    trial.redraws = attempt;
    return trial;
  };
  const SuiteSetup::HiddenAttemptSlot slot = setup.ClaimHiddenAttempt(key.domain, key.target);
  if (!slot.search) {
    const uint64_t attempt = slot.answer.get();  // rethrows if the search failed
    TrialWorld trial = build(draw(attempt), attempt);
    trial.world->Reset(seed);
    return trial;
  }
  try {
    for (uint64_t attempt = 0; attempt < kMaxHiddenAttempts; ++attempt) {
      // Most draws show the target: each is checked on a world built for viewing only, the chosen one then built
      // in full.
      Domain domain = draw(attempt);
      if (!TargetInView(*suite.world->CreateForViewing(domain), domain, target)) {
        TrialWorld trial = build(std::move(domain), attempt);
        trial.world->Reset(seed);  // the trial starts from the domain as built, with the world seeded for this domain
        slot.search->set_value(attempt);
        return trial;
      }
    }
    throw InputError(suite.path, "targets",
                     "no generated domain hides the target from the world's view in " +
                         std::to_string(kMaxHiddenAttempts) + " attempts (domain " + std::to_string(key.domain) + ")");
  } catch (...) {
    slot.search->set_exception(std::current_exception());  // the waiting trials fail the same way
    throw;
  }
}

// Records, at every decision, the policy's P(target in c), its P(the one target is in c) (derived from the first
// when the policy gives none), P(target in c | some container hides one) (derived from the first), and whether a
// target really was hidden in c then. The episode has checked that each has one probability per container.
class CalibrationRecorder final : public EpisodeObserver {
 public:
  CalibrationRecorder(const Domain& truth, int target, TrialRecord& record)
      : truth_(truth), target_(target), record_(record) {}
  void OnDecision(const SearchContext& context, const Decision& decision) override {
    const std::vector<double> the_one =
        decision.p_the_one.empty() ? ProbabilityOfTheOneTarget(decision.p_target) : decision.p_the_one;
    const std::vector<double> given_some = ProbabilityGivenSomeTarget(decision.p_target);
    for (size_t c = 0; c < decision.p_target.size(); ++c) {
      bool hidden_target = false;
      for (int id : truth_.ObjectsIn(static_cast<int>(c))) {
        hidden_target |= truth_.objects[static_cast<size_t>(id)].type == target_ && context.belief.Find(id) == nullptr;
      }
      record_.calibration_p.push_back(decision.p_target[c]);
      record_.calibration_p_one.push_back(the_one[c]);
      record_.calibration_p_task.push_back(given_some[c]);
      record_.calibration_in.push_back(hidden_target ? 1 : 0);
    }
  }

 private:
  const Domain& truth_;
  int target_;
  TrialRecord& record_;
};

// The containers fully known when the search begins (after the first looks): a learning sequence leaves them out.
// The task hides a target from the first looks, so a container in full view never holds one; learning such
// containers would teach the prior that targets are rarer than they are.
class StartKnowledge final : public EpisodeObserver {
 public:
  explicit StartKnowledge(bool active) : active_(active) {}
  void OnDecision(const SearchContext& context, const Decision&) override {
    if (active_ && !taken_) known_ = FullyKnownContainers(context.belief);
    taken_ = true;
  }
  const std::vector<int>& known() const { return known_; }

 private:
  bool active_, taken_ = false;
  std::vector<int> known_;
};

}  // namespace

size_t TrialKey::Index(const Suite& suite) const {
  return (static_cast<size_t>(domain) * suite.targets.size() + static_cast<size_t>(target)) * suite.policies.size() +
         static_cast<size_t>(policy);
}

TrialKey TrialKey::FromIndex(const Suite& suite, size_t index) {
  TrialKey key;
  key.policy = static_cast<int>(index % suite.policies.size());
  index /= suite.policies.size();
  key.target = static_cast<int>(index % suite.targets.size());
  key.domain = static_cast<int>(index / suite.targets.size());
  return key;
}

SuiteSetup::SuiteSetup(const Suite& s, const PolicyRegistry& r)
    : suite(s),
      registry(r),
      generator(s.catalog, s.generator, s.path),
      prior(Fit(TrainingContainers(s.training_containers), s.path + " (generated training containers)")) {
  for (const SuitePolicy& policy : s.policies) {
    if (fixed_priors_.count(policy.training_containers)) continue;
    fixed_priors_.emplace(policy.training_containers,
                          policy.training_containers == s.training_containers
                              ? prior
                              : Fit(TrainingContainers(policy.training_containers),
                                    s.path + " (" + std::to_string(policy.training_containers) +
                                        " generated training containers)"));
  }
}

std::vector<TypeCounts> SuiteSetup::TrainingContainers(int count) const {
  return generator.TrainingContainers(suite.seed, count);
}

CompositionPrior SuiteSetup::Fit(const std::vector<TypeCounts>& containers, const std::string& source) const {
  return FitPrior(TypeNames(suite.catalog), containers, suite.prior_fit, source);
}

TrialPrior SuiteSetup::FixedPrior(int policy) const {
  const int count = suite.policies[static_cast<size_t>(policy)].training_containers;
  return {&fixed_priors_.at(count), count, false};
}

SuiteSetup::HiddenAttemptSlot SuiteSetup::ClaimHiddenAttempt(int domain, int target) const {
  const std::lock_guard<std::mutex> lock(hidden_mutex_);
  HiddenAttemptSlot slot;
  const auto it = hidden_attempts_.find({domain, target});
  if (it != hidden_attempts_.end()) {
    slot.answer = it->second;
  } else {
    slot.search = std::make_shared<std::promise<uint64_t>>();
    slot.answer = slot.search->get_future().share();
    hidden_attempts_.emplace(std::make_pair(domain, target), slot.answer);
  }
  return slot;
}

uint64_t SuiteSetup::WorldSeed(const TrialKey& key) const {
  return MixSeeds(MixSeeds(suite.seed ^ 0x5EED0F3A7C0DE5ULL, static_cast<uint64_t>(key.domain)),
                  static_cast<uint64_t>(key.target));
}

uint64_t SuiteSetup::TrialSeed(const TrialKey& key) const {
  return MixSeeds(MixSeeds(suite.seed, static_cast<uint64_t>(key.domain)),
             static_cast<uint64_t>(key.target) * 1000003ULL + static_cast<uint64_t>(key.policy));
}

TrialWorld BuildTrialWorld(const SuiteSetup& setup, const TrialKey& key) {
  return MakeTrialWorld(setup, key, setup.suite.targets[static_cast<size_t>(key.target)].type, setup.WorldSeed(key));
}

TrialWorldCache::TrialWorldCache() = default;
TrialWorldCache::~TrialWorldCache() = default;

TrialRecord RunTrial(const SuiteSetup& setup, const TrialKey& key, const TrialObserverFactory& observe,
                     TrialWorldCache* cache, const TrialPrior* prior) {
  const TrialPrior trial_prior = prior != nullptr ? *prior : setup.FixedPrior(key.policy);
  const Suite& suite = setup.suite;
  const SuitePolicy& policy_spec = suite.policies[static_cast<size_t>(key.policy)];
  const SuiteTarget& target = suite.targets[static_cast<size_t>(key.target)];
  TrialRecord record;
  record.trial = key.Index(suite);
  record.policy = policy_spec.name;
  record.policy_label = policy_spec.label;
  record.target = target.name;
  record.target_label = target.label;
  record.domain = key.domain;
  record.seed = setup.TrialSeed(key);
  record.prior_containers = trial_prior.training_containers;

  std::unique_ptr<TrialWorld> made;
  if (cache != nullptr && cache->world_ && cache->domain_ == key.domain && cache->target_ == key.target) {
    cache->world_->world->Reset(setup.WorldSeed(key));  // as built, seeded as a new world would be
  } else {
    if (cache != nullptr) cache->world_.reset();  // one world at a time per thread, not the last group's as well
    made = std::make_unique<TrialWorld>(BuildTrialWorld(setup, key));
    if (cache != nullptr) {
      cache->world_ = std::move(made);
      cache->domain_ = key.domain;
      cache->target_ = key.target;
    }
  }
  const TrialWorld& trial_world = made ? *made : *cache->world_;
  const Domain& domain = *trial_world.domain;
  std::unique_ptr<Policy> policy;
  try {
    policy = setup.registry.Create(policy_spec.name, policy_spec.values);
  } catch (const InputError& e) {
    // The suite made this policy once when it was loaded; one that fails now (a Python constructor that raises on
    // some trials) fails its trial, as a policy that throws from Choose does, not the run.
    record.episode.status = EpisodeStatus::kPolicyFailure;
    record.episode.detail = std::string("the policy could not be made: ") + e.what();
    record.domain_redraws = trial_world.redraws;
    return record;
  }
  SearchBelief belief(*trial_prior.prior, suite.catalog, domain.containers, policy->posterior_options());
  Rng rng(record.seed);
  EpisodeOptions options;
  options.max_removals = suite.max_removals;
  options.planning_budget_s = suite.planning_budget_s;
  options.ground_truth = &domain;
  CalibrationRecorder calibration(domain, target.type, record);
  const std::unique_ptr<EpisodeObserver> watcher = observe ? observe(key, *trial_world.world, domain) : nullptr;
  StartKnowledge start(trial_prior.learns);
  ObserverList observers({&calibration, &start, watcher.get()});
  record.episode =
      RunEpisode(*trial_world.world, *policy, belief, SearchTask(target.type, &domain), rng, options, &observers);
  record.domain_redraws = trial_world.redraws;
  if (trial_prior.learns) record.learnt_containers = LearntContainers(belief, start.known(), record, suite.catalog);
  for (const EpisodeResult::Removal& r : record.episode.removals) {
    const DomainObject& o = domain.objects[static_cast<size_t>(r.object)];
    record.removed_types.push_back(suite.catalog.type(static_cast<size_t>(o.type)).name);
  }
  return record;
}

}  // namespace rummage
