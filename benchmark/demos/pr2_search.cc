#include "benchmark/demos/pr2_search.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/json_io.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/search_task.h"
#include "env/world_registry.h"
#include "inference/prior_fit.h"
#include "planners/policy_registry.h"

namespace rummage {
namespace {

// Follows the episode and keeps a row per step: the first looks together, then each removal carried out. A row's
// probabilities are those the policy decides on next (its Decision's p_target), or, after the last step, the
// model's estimate then (ContainerBelief caches it for every cupboard the step did not change, so those are the
// numbers the policy saw).
class NarrativeObserver final : public EpisodeObserver {
 public:
  NarrativeObserver(const Catalog& catalog, int target, uint64_t seed, Pr2SearchResult& result,
                    std::function<void(const Pr2SearchResult&, const Pr2SearchStep&)> on_row)
      : catalog_(catalog), target_(target), rng_(seed), result_(result), on_row_(std::move(on_row)) {}

  void OnEpisodeStart(const SearchContext& context) override {
    belief_ = &context.belief;
    pending_ = Pr2SearchStep{"first looks", -1, {}, false, {}, {}, 0.0};
    open_ = true;
  }

  void OnStep(const Action& action, const StepResult& result) override {
    if (!result.ok) return;
    if (action.kind == Action::Kind::kRemove) {
      const SeenObject* o = belief_->Find(action.object);
      const int c = o != nullptr ? o->container : -1;
      pending_ = Pr2SearchStep{fmt::format("remove {} from {}", o != nullptr ? TypeName(o->type) : "object",
                                           c >= 0 ? result_.cupboards[static_cast<size_t>(c)] : "?"),
                               c, {}, false, {}, {}, 0.0};
      open_ = true;
    }
    for (const ObjectSighting& s : result.observation.objects) {
      pending_.seen.push_back(TypeName(s.type));
      if (s.type == target_) {
        pending_.target_seen = true;
        found_in_ = s.container;
      }
    }
    pending_.motion_s += result.info.motion_s;
  }

  void OnDecision(const SearchContext& context, const Decision& decision) override {
    (void)context;
    if (open_ && !decision.p_target.empty()) Close(decision.p_target);
  }

  void OnEpisodeEnd(const EpisodeResult& result) override {
    (void)result;
    if (!open_) return;
    std::vector<double> p;
    for (int c = 0; c < belief_->num_containers(); ++c) {
      p.push_back(belief_->container(c).Estimate(rng_).p_in[static_cast<size_t>(target_)]);
    }
    Close(p);
  }

 private:
  std::string TypeName(int type) const {
    return type >= 0 && type < static_cast<int>(catalog_.size()) ? catalog_.type(static_cast<size_t>(type)).name : "?";
  }
  void Close(std::vector<double> p) {
    if (found_in_ >= 0 && found_in_ < static_cast<int>(p.size())) p[static_cast<size_t>(found_in_)] = 1.0;
    pending_.p_target = p;
    pending_.p_the_one = ProbabilityOfTheOneTarget(p);
    result_.steps.push_back(pending_);
    open_ = false;
    if (on_row_) on_row_(result_, result_.steps.back());
  }

  const Catalog& catalog_;
  int target_;
  Rng rng_;
  SearchBelief* belief_ = nullptr;  // the episode's; only read until its end
  Pr2SearchStep pending_;
  bool open_ = false;
  int found_in_ = -1;
  Pr2SearchResult& result_;  // rows are added to it
  std::function<void(const Pr2SearchResult&, const Pr2SearchStep&)> on_row_;
};

std::string Relative(const JsonField& field, const std::filesystem::path& dir) {
  const std::string path = (dir / field.AsString()).lexically_normal().string();
  if (!std::filesystem::exists(path)) field.Fail("no such file " + path);
  return path;
}

}  // namespace

Pr2SearchSetup ReadPr2Search(const std::string& demo_file) {
  const nlohmann::json json = ReadJsonFile(demo_file);
  const JsonField root(json, demo_file);
  root.ExpectObject();
  root.ExpectOnlyKeys({"description", "catalog", "training", "domain", "policy", "seed", "mujoco"});
  const std::filesystem::path dir = std::filesystem::path(demo_file).parent_path();
  Pr2SearchSetup setup;
  setup.catalog_path = Relative(root["catalog"], dir);
  setup.training_path = Relative(root["training"], dir);
  setup.domain_path = Relative(root["domain"], dir);
  setup.catalog = Catalog::Load(setup.catalog_path);
  setup.domain = Domain::FromJson(ReadJsonFile(setup.domain_path), setup.catalog, setup.domain_path);
  std::vector<std::string> types;
  for (const ObjectType& t : setup.catalog.types()) types.push_back(t.name);
  setup.prior = FitPrior(types, LoadTrainingContainers(setup.training_path), PriorFitOptions{}, setup.training_path);
  setup.seed = root.Has("seed") ? root["seed"].AsUint64() : 2013;

  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  const JsonField policy_block = root["policy"];
  policy_block.ExpectOnlyKeys({"name", "params"});
  setup.policy_name = policy_block["name"].AsString();
  policies.Require(setup.policy_name, demo_file, policy_block["name"].path());
  static const nlohmann::json kNoParams = nullptr;
  setup.policy_params = policies.ValidateParams(
      setup.policy_name, policy_block.Has("params") ? policy_block["params"].value() : kNoParams, demo_file,
      policy_block.path() + ".params");
  setup.mujoco = root["mujoco"].value();
  return setup;
}

Pr2SearchResult RunPr2Search(const std::string& demo_file, const Pr2SearchHooks& hooks) {
  const Pr2SearchSetup setup = ReadPr2Search(demo_file);
  const Catalog& catalog = setup.catalog;
  const Domain& domain = setup.domain;
  const CompositionPrior& prior = *setup.prior;
  const uint64_t seed = setup.seed;
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  const std::unique_ptr<Policy> policy = policies.Create(setup.policy_name, setup.policy_params);

  WorldRegistry worlds;
  RegisterMujocoWorld(worlds);
  const std::unique_ptr<WorldFactory> factory = worlds.Require("mujoco", demo_file, "mujoco")
                                                    .configure(WorldConfig{demo_file, &setup.mujoco, CostModel::kUnit,
                                                                           &catalog, setup.catalog_path});
  const std::unique_ptr<World> world = factory->Create(domain);
  world->Reset(seed);

  Pr2SearchResult result;
  for (const ContainerGeometry& c : domain.containers) result.cupboards.push_back(c.name);
  result.target = catalog.type(static_cast<size_t>(domain.target_type)).name;
  NarrativeObserver narrative(catalog, domain.target_type, seed + 1, result, hooks.on_row);
  EpisodeObserver* extra = hooks.observe ? hooks.observe(*world, domain, catalog) : nullptr;
  ObserverList observers({&narrative, extra});
  SearchBelief belief(prior, catalog, domain.containers, policy->posterior_options());
  Rng rng(seed);
  EpisodeOptions options;
  options.max_removals = 30;
  result.episode = RunEpisode(*world, *policy, belief, SearchTask(domain.target_type, &domain), rng, options, &observers);
  return result;
}

std::vector<std::string> NarrativeDepartures(const Pr2SearchResult& result) {
  std::vector<std::string> departures;
  const auto index = [&](const char* name) {
    for (size_t c = 0; c < result.cupboards.size(); ++c) {
      if (result.cupboards[c] == name) return static_cast<int>(c);
    }
    return -1;
  };
  const int n = index("N"), s = index("S");
  if (n < 0 || s < 0) return {"the domain has no cupboards named N and S"};
  const auto argmax = [](const std::vector<double>& p) {
    return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  };
  const auto name = [&](int c) { return result.cupboards[static_cast<size_t>(c)]; };
  const std::vector<Pr2SearchStep>& steps = result.steps;
  if (steps.size() != 4) departures.push_back(fmt::format("{} removals, not 3", static_cast<int>(steps.size()) - 1));
  if (steps.empty()) return departures;
  // (a)
  const std::vector<double>& a = steps[0].p_target;
  if (argmax(a) != n) departures.push_back("(a) after the first looks the likeliest is " + name(argmax(a)) + ", not N");
  for (size_t c = 0; c < a.size(); ++c) {
    if (static_cast<int>(c) != n && static_cast<int>(c) != s && a[c] >= a[static_cast<size_t>(s)]) {
      departures.push_back("(a) after the first looks " + name(static_cast<int>(c)) + " is as likely as S");
    }
  }
  if (steps.size() < 2) return departures;
  // (b)
  const Pr2SearchStep& b = steps[1];
  bool red = false;
  for (const std::string& t : b.seen) red |= t.rfind("red", 0) == 0;
  if (b.container != n) departures.push_back("(b) the first removal is from " + (b.container >= 0 ? name(b.container) : "?") + ", not N");
  if (!red) departures.push_back("(b) the first removal revealed no red object");
  if (!(b.p_target[static_cast<size_t>(n)] < a[static_cast<size_t>(n)])) departures.push_back("(b) P(target in N) did not fall");
  if (!(b.p_the_one[static_cast<size_t>(s)] > steps[0].p_the_one[static_cast<size_t>(s)])) {
    departures.push_back("(b) P(the target is in S) did not rise");
  }
  if (argmax(b.p_target) != s) departures.push_back("(b) after it the likeliest is " + name(argmax(b.p_target)) + ", not S");
  if (steps.size() < 3) return departures;
  // (c)
  const Pr2SearchStep& c = steps[2];
  if (c.container != s) departures.push_back("(c) the second removal is from " + (c.container >= 0 ? name(c.container) : "?") + ", not S");
  if (c.p_target[static_cast<size_t>(s)] != 0.0) {
    departures.push_back(fmt::format("(c) after it P(target in S) is {:.3g}, not 0", c.p_target[static_cast<size_t>(s)]));
  }
  if (argmax(c.p_target) != n) departures.push_back("(c) after it the likeliest is " + name(argmax(c.p_target)) + ", not N");
  if (steps.size() < 4) return departures;
  // (d)
  const Pr2SearchStep& d = steps[3];
  if (d.container != n) departures.push_back("(d) the third removal is from " + (d.container >= 0 ? name(d.container) : "?") + ", not N");
  if (!d.target_seen) departures.push_back("(d) the third removal did not reveal the target");
  if (result.episode.status != EpisodeStatus::kFound) {
    departures.push_back(std::string("the episode ended ") + EpisodeStatusName(result.episode.status) + ", not found");
  }
  return departures;
}

std::string Pr2SearchCsv(const Pr2SearchResult& result) {
  std::string csv = "step,what,cupboard,p_target,p_the_one,seen,target_seen,motion_s\n";
  for (size_t k = 0; k < result.steps.size(); ++k) {
    const Pr2SearchStep& step = result.steps[k];
    std::string seen;
    for (const std::string& t : step.seen) seen += (seen.empty() ? "" : " ") + t;
    for (size_t c = 0; c < result.cupboards.size(); ++c) {
      csv += fmt::format("{},{},{},{:.6f},{:.6f},{},{},{:.3f}\n", k, step.what, result.cupboards[c], step.p_target[c],
                         step.p_the_one[c], seen, step.target_seen ? 1 : 0, step.motion_s);
    }
  }
  return csv;
}

nlohmann::json Pr2SearchJson(const Pr2SearchResult& result) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Pr2SearchStep& step : result.steps) {
    steps.push_back({{"what", step.what},
                     {"cupboard", step.container >= 0 ? result.cupboards[static_cast<size_t>(step.container)] : ""},
                     {"seen", step.seen},
                     {"target_seen", step.target_seen},
                     {"p_target", step.p_target},
                     {"p_the_one", step.p_the_one},
                     {"motion_s", step.motion_s}});
  }
  const std::vector<std::string> departures = NarrativeDepartures(result);
  return {{"cupboards", result.cupboards},
          {"target", result.target},
          {"status", EpisodeStatusName(result.episode.status)},
          {"items_moved", result.episode.removals.size()},
          {"refusals", result.episode.refusals},
          {"motion_s", result.episode.motion_s},
          {"arm_planning_s", result.episode.arm_planning_s},
          {"max_disturbance_m", result.episode.max_disturbance_m},
          {"steps", steps},
          {"narrative_holds", departures.empty()},
          {"narrative_departures", departures}};
}

}  // namespace rummage
