#include "benchmark/runner/trial.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <set>

#include "env/mujoco/egl_context.h"
#include "env/mujoco/mujoco_world.h"
#include "env/shelf_sim/shelf_world.h"
#include "core/error.h"
#include "planners/search_belief.h"

namespace rummage {
namespace {


double Round(double value, double scale) { return std::round(value * scale) / scale; }

std::vector<std::string> TypeNames(const Catalog& catalog) {
  std::vector<std::string> names;
  for (const ObjectType& t : catalog.types()) names.push_back(t.name);
  return names;
}

// Stop a trial whose policy keeps asking for refused actions, or keeps looking without seeing anything new.
constexpr int kMaxRefusals = 20, kMaxEmptyLooks = 10;

// The suite's world for one domain. MuJoCo rendering needs an OpenGL context current on this thread: one per
// worker thread, made on first use and kept for the thread's life.
std::unique_ptr<World> MakeWorld(const Suite& suite, const Domain& domain) {
  if (suite.world == "mujoco") {
    thread_local std::unique_ptr<EglContext> egl = EglContext::Create();
    return std::make_unique<MujocoWorld>(domain, suite.catalog, suite.objects, suite.mujoco);
  }
  return std::make_unique<ShelfWorld>(domain, suite.world_options);
}

// The generator hides targets under the shelf world's front-layer model. In the rendered world a target can still
// be in view at the start (over shorter objects, from a raised viewpoint), which would make the search trivial:
// there, domains are redrawn (from further, deterministic indices) until no target is in view of the first looks
// (judged on the truth, not through the noisy detector).
constexpr uint64_t kMaxHiddenAttempts = 30;

// A trial's domain and the world built on it (the world refers to the domain, so both live on the heap).
struct TrialWorld {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<World> world;
  uint64_t redraws = 0;  // how many generated domains were passed over because a target was in view
};

TrialWorld MakeTrialWorld(const SuiteSetup& setup, const TrialKey& key, int target, uint64_t seed) {
  const Suite& suite = setup.suite;
  const auto build = [&](uint64_t attempt) {
    TrialWorld trial;
    trial.domain = std::make_unique<Domain>(
        setup.generator.Generate(suite.seed, static_cast<uint64_t>(key.domain) + (attempt << 32), target));
    trial.world = MakeWorld(suite, *trial.domain);
    trial.redraws = attempt;
    return trial;
  };
  if (suite.world != "mujoco") return build(0);
  const SuiteSetup::HiddenAttemptSlot slot = setup.ClaimHiddenAttempt(key.domain, key.target);
  if (!slot.search) {
    TrialWorld trial = build(slot.answer.get());  // rethrows if the search failed
    static_cast<MujocoWorld&>(*trial.world).Reset(seed);
    return trial;
  }
  try {
    for (uint64_t attempt = 0; attempt < kMaxHiddenAttempts; ++attempt) {
      TrialWorld trial = build(attempt);
      auto& world = static_cast<MujocoWorld&>(*trial.world);
      bool visible = false;
      for (int c = 0; c < world.num_containers() && !visible; ++c) {
        for (int id : world.VisibleObjects(c)) visible |= trial.domain->objects[static_cast<size_t>(id)].type == target;
      }
      if (!visible) {
        world.Reset(seed);  // the trial starts from the scene as built, with the detector seeded for this domain
        slot.search->set_value(attempt);
        return trial;
      }
    }
    throw InputError(suite.path, "targets",
                     "no generated domain hides the target from the rendered view in " +
                         std::to_string(kMaxHiddenAttempts) + " attempts (domain " + std::to_string(key.domain) + ")");
  } catch (...) {
    slot.search->set_exception(std::current_exception());  // the waiting trials fail the same way
    throw;
  }
}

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
      prior(FitPrior(TypeNames(s.catalog), generator.TrainingContainers(s.seed, s.training_containers), s.prior_fit,
                     s.path + " (generated training containers)")) {}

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

nlohmann::json RunTrial(const SuiteSetup& setup, const TrialKey& key) {
  const Suite& suite = setup.suite;
  const SuitePolicy& policy_spec = suite.policies[static_cast<size_t>(key.policy)];
  const SuiteTarget& target = suite.targets[static_cast<size_t>(key.target)];
  const uint64_t seed = setup.TrialSeed(key);
  const TrialWorld trial_world = MakeTrialWorld(setup, key, target.type, setup.WorldSeed(key));
  const Domain& domain = *trial_world.domain;
  const std::unique_ptr<Policy> policy = setup.registry.Create(policy_spec.name, policy_spec.values);

  World& world = *trial_world.world;
  SearchBelief belief(setup.prior, suite.catalog, domain.containers, policy->posterior_options());
  Rng rng(seed);
  SearchContext context{world, belief, target.type, rng, policy->needs_ground_truth() ? &domain : nullptr, ""};

  double cost = 0.0, disturbance = 0.0;
  int looks = 0;
  bool target_reported_truly = false;  // a reported target is one (a noisy detector can report others as it)
  const auto apply = [&](const StepResult& r) {
    for (const ObjectSighting& s : r.observation.objects) {
      target_reported_truly |= s.type == target.type && domain.objects[static_cast<size_t>(s.object)].type == target.type;
    }
    if (r.info.contains("disturbance_m")) disturbance = std::max(disturbance, r.info["disturbance_m"].get<double>());
    belief.Apply(r.observation);
  };
  for (int c = 0; c < world.num_containers(); ++c) {
    const StepResult r = world.Step(Action::Look(c));
    apply(r);
    cost += r.cost;
    ++looks;
  }
  policy->Reset(context);

  nlohmann::json removals = nlohmann::json::array();
  std::vector<double> planning_ms, calibration_p;
  std::vector<int> calibration_in;
  std::set<int> visited;
  int refusals = 0, empty_looks = 0;
  std::string status = "found";
  while (!belief.TypeSeen(target.type)) {
    if (static_cast<int>(removals.size()) >= suite.max_removals) {
      status = "budget";
      break;
    }
    const auto start = std::chrono::steady_clock::now();
    const std::vector<double> predictions = policy->Predictions(context);
    const Action action = policy->Choose(context);
    planning_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    for (size_t c = 0; c < predictions.size(); ++c) {
      bool hidden_target = false;
      for (int id : domain.ObjectsIn(static_cast<int>(c))) {
        hidden_target |= domain.objects[static_cast<size_t>(id)].type == target.type && belief.Find(id) == nullptr;
      }
      calibration_p.push_back(Round(predictions[c], 1e4));
      calibration_in.push_back(hidden_target ? 1 : 0);
    }
    const StepResult result = world.Step(action);
    if (!result.ok) {
      context.last_error = result.error;
      if (++refusals >= kMaxRefusals) {
        status = "policy_error: " + result.error;
        break;
      }
      continue;
    }
    context.last_error.clear();
    cost += result.cost;
    if (action.kind == Action::Kind::kLook) {
      ++looks;
      // The policy looked again and nothing changed: it has nothing left to try. Unless a noisy detector missed
      // something in view, which another look may catch (up to kMaxEmptyLooks in a row).
      const bool nothing_new = result.observation.objects.empty() && result.observation.free_space.empty();
      empty_looks = nothing_new ? empty_looks + 1 : 0;
      if (nothing_new && (result.info.value("missed_detections", 0) == 0 || empty_looks >= kMaxEmptyLooks)) {
        status = "gave_up";
        break;
      }
    } else {
      const DomainObject& o = domain.objects[static_cast<size_t>(action.object)];
      removals.push_back({{"container", o.container}, {"type", suite.catalog.type(static_cast<size_t>(o.type)).name}});
      visited.insert(o.container);
      belief.MarkRemoved(action.object);
    }
    apply(result);
  }
  if (status == "found" && !target_reported_truly) status = "false_detection";
  double total_ms = 0.0;
  for (double& ms : planning_ms) {
    total_ms += ms;
    ms = Round(ms, 1e3);
  }
  return {{"trial", key.Index(suite)},
          {"policy", policy_spec.name},
          {"policy_label", policy_spec.label},
          {"target", target.name},
          {"domain", key.domain},
          {"seed", seed},
          {"found", status == "found"},
          {"status", status},
          {"items_moved", removals.size()},
          {"containers_visited", visited.size()},
          {"looks", looks},
          {"cost", Round(cost, 1e6)},
          {"decisions", planning_ms.size()},
          {"refusals", refusals},
          {"max_disturbance_m", Round(disturbance, 1e6)},
          {"domain_redraws", trial_world.redraws},
          {"removals", removals},
          {"calibration", {{"p", calibration_p}, {"in", calibration_in}}},
          {"timing", {{"planning_ms", planning_ms}, {"planning_ms_total", Round(total_ms, 1e3)}}}};
}

}  // namespace rummage
