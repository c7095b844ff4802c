// Each built-in policy on small hand-made domains where the right choice is known.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <set>

#include <memory>

#include "env/shelf_sim/shelf_world.h"
#include "inference/prior_fit.h"
#include "planners/episode.h"
#include "planners/policy_registry.h"
#include "planners/search_belief.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;

// A row of objects of one type side by side along the front of container c, starting at x = 0, depth y0.
void AddRow(Domain& d, int c, const char* type, int count, double y0 = 0.0) {
  const auto& size = KitchenCatalog().type(static_cast<size_t>(Type(type))).size;
  for (int i = 0; i < count; ++i) {
    d.objects.push_back({Type(type), c, Box3{{i * size[0], y0, 0.0}, {(i + 1) * size[0], y0 + size[1], size[2]}}});
  }
}

// One policy on one domain: Choose() asks for the first decision after the initial looks; Run() runs a whole
// episode through the runner's own loop (RunEpisode) on a fresh world, belief and generator of the same seed.
class Harness {
 public:
  Harness(Domain domain, const std::string& policy, uint64_t seed, ShelfWorldOptions options = ShelfWorldOptions{})
      : domain_(std::move(domain)), options_(options), seed_(seed), world_(domain_, options), rng_(seed) {
    RegisterBuiltinPolicies(registry_);
    policy_name_ = policy;
    policy_ = MakePolicy();
    belief_ = std::make_unique<SearchBelief>(KitchenPrior(), KitchenCatalog(), domain_.containers,
                                             policy_->posterior_options());
    context_ = std::make_unique<SearchContext>(world_, *belief_, domain_.target_type, rng_,
                                               policy_->needs_ground_truth() ? &domain_ : nullptr);
    for (int c = 0; c < world_.num_containers(); ++c) belief_->Apply(world_.Step(Action::Look(c)).observation);
    policy_->Reset(*context_);
  }

  Action Choose() {
    const Decision d = policy_->Choose(*context_);
    EXPECT_EQ(d.status, Decision::Status::kAct) << d.reason;
    return d.action;
  }
  int ContainerOf(const Action& a) const { return domain_.objects.at(static_cast<size_t>(a.object)).container; }

  // Runs until the target is seen; returns the containers removals came from. Every decision must be a removal
  // the world carries out.
  std::vector<int> Run(int budget = 100) {
    ShelfWorld world(domain_, options_);
    const std::unique_ptr<Policy> policy = MakePolicy();
    SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain_.containers, policy->posterior_options());
    Rng rng(seed_);
    EpisodeOptions options;
    options.max_removals = budget;
    options.ground_truth = &domain_;
    const EpisodeResult result =
        RunEpisode(world, *policy, belief, SearchTask(domain_.target_type, &domain_), rng, options);
    EXPECT_EQ(result.status, EpisodeStatus::kFound) << EpisodeStatusName(result.status) << ": " << result.detail;
    EXPECT_EQ(result.refusals, 0);
    std::vector<int> containers;
    for (const EpisodeResult::Removal& r : result.removals) containers.push_back(r.container);
    return containers;
  }

 private:
  std::unique_ptr<Policy> MakePolicy() const {
    return registry_.Create(policy_name_, registry_.ValidateParams(policy_name_, nullptr, "test", "policy"));
  }

  Domain domain_;
  ShelfWorldOptions options_;
  uint64_t seed_;
  ShelfWorld world_;
  Rng rng_;
  PolicyRegistry registry_;
  std::string policy_name_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<SearchBelief> belief_;
  std::unique_ptr<SearchContext> context_;
};

TEST(SimGeomPolicyTest, SkipsAContainerWhoseHiddenSpaceCannotHoldTheTarget) {
  // Both containers show the same four cans across the front. Behind them, container 0 has 21 cm of depth (a
  // 24 cm pot cannot fit), container 1 has 27 cm. The pot is in container 1.
  Domain d;
  d.containers = {ContainerGeometry{"shallow", {0.40, 0.28, 0.30}, 0.02},
                  ContainerGeometry{"deep", {0.40, 0.34, 0.30}, 0.02}};
  AddRow(d, 0, "can", 4);
  AddRow(d, 1, "can", 4);
  d.objects.push_back({Type("pot"), 1, Box3{{0.0, 0.09, 0.0}, {0.24, 0.33, 0.16}}});
  d.target_type = Type("pot");
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Harness sim_geom(d, "sim-geom", seed);
    EXPECT_EQ(sim_geom.ContainerOf(sim_geom.Choose()), 1) << "seed " << seed;
  }
  // Sim cannot tell them apart: over seeds it picks both.
  std::set<int> sim_choices;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    Harness sim(d, "sim", seed);
    sim_choices.insert(sim.ContainerOf(sim.Choose()));
  }
  EXPECT_EQ(sim_choices.size(), 2u);
}

TEST(SimPolicyTest, SearchesWhereTheTargetsCompanionsAre) {
  // Training: cups come with glasses, not with detergent. Same geometry, different visible types.
  Domain d;
  d.containers = {ContainerGeometry{"detergents", {0.40, 0.34, 0.30}, 0.02},
                  ContainerGeometry{"glasses", {0.40, 0.34, 0.30}, 0.02}};
  AddRow(d, 0, "detergent", 4);
  AddRow(d, 1, "glass", 5);
  d.objects.push_back({Type("cup"), 1, Box3{{0.0, 0.20, 0.0}, {0.08, 0.28, 0.10}}});
  d.target_type = Type("cup");
  for (const char* policy : {"sim", "sim-geom"}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      Harness h(d, policy, seed);
      EXPECT_EQ(h.ContainerOf(h.Choose()), 1) << policy << " seed " << seed;
    }
  }
}

TEST(SystematicPolicyTest, EmptiesOneContainerBeforeTheNext) {
  Domain d;
  d.containers = {ContainerGeometry{"a", {0.40, 0.30, 0.30}, 0.02}, ContainerGeometry{"b", {0.40, 0.30, 0.30}, 0.02},
                  ContainerGeometry{"c", {0.40, 0.30, 0.30}, 0.02}};
  for (int c = 0; c < 3; ++c) AddRow(d, c, "bowl", 2);
  d.objects.push_back({Type("cup"), 2, Box3{{0.0, 0.20, 0.0}, {0.08, 0.28, 0.10}}});
  d.target_type = Type("cup");
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Harness h(d, "systematic", seed);
    const std::vector<int> containers = h.Run();
    ASSERT_FALSE(containers.empty());
    // Non-interleaved: once the policy leaves a container it never comes back.
    std::set<int> left;
    for (size_t i = 1; i < containers.size(); ++i) {
      if (containers[i] != containers[i - 1]) {
        left.insert(containers[i - 1]);
        EXPECT_FALSE(left.count(containers[i])) << "seed " << seed;
      }
    }
    EXPECT_EQ(containers.back(), 2);
  }
}

TEST(OraclePolicyTest, RemovesOnlyWhatBlocksTheCheapestView) {
  // Two cups: one behind two objects in container 0, one behind a single can in container 1.
  Domain d;
  d.containers = {ContainerGeometry{"two", {0.40, 0.40, 0.30}, 0.02}, ContainerGeometry{"one", {0.40, 0.40, 0.30}, 0.02}};
  d.objects.push_back({Type("bowl"), 0, Box3{{0.0, 0.0, 0.0}, {0.16, 0.16, 0.08}}});
  d.objects.push_back({Type("bowl"), 0, Box3{{0.0, 0.16, 0.0}, {0.16, 0.32, 0.08}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.02, 0.32, 0.0}, {0.10, 0.40, 0.10}}});
  AddRow(d, 1, "bowl", 2);
  d.objects.push_back({Type("cup"), 1, Box3{{0.02, 0.20, 0.0}, {0.10, 0.28, 0.10}}});
  d.target_type = Type("cup");
  Harness h(d, "oracle", 1);
  EXPECT_EQ(h.Run(), (std::vector<int>{1}));
}

// A shelf world whose looks are said to be rendered: ViewWithout answers from a given rule of sight (the oracle's
// input in the MuJoCo world), while everything else is the shelf world's.
class RenderedViewWorld final : public World {
 public:
  using Sight = std::function<std::vector<int>(int c, const std::set<int>& removed)>;
  RenderedViewWorld(ShelfWorld& inner, Sight sight) : inner_(inner), sight_(std::move(sight)) {}
  int num_containers() const override { return inner_.num_containers(); }
  const ContainerGeometry& container(int c) const override { return inner_.container(c); }
  double ActionCost(const Action& a) const override { return inner_.ActionCost(a); }
  StepResult Step(const Action& a) override { return inner_.Step(a); }
  void Reset(uint64_t seed) override { inner_.Reset(seed); }
  std::vector<int> RemovableObjects(int c) const override { return inner_.RemovableObjects(c); }
  std::vector<int> ObjectsInView(int c) override { return inner_.ObjectsInView(c); }
  std::optional<std::vector<int>> ViewWithout(int c, const std::vector<int>& removed) const override {
    ++views;
    return sight_(c, std::set<int>(removed.begin(), removed.end()));
  }
  mutable int views = 0;

 private:
  ShelfWorld& inner_;
  Sight sight_;
};

// The oracle's removals, in order, until its plan runs out (it then moves whatever it can).
std::vector<int> OraclePlan(const Domain& d, const RenderedViewWorld::Sight& sight, bool front_layer,
                            int* views = nullptr) {
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  ShelfWorld shelf(d, ShelfWorldOptions{});
  RenderedViewWorld world(shelf, sight);
  const auto policy = registry.Create("oracle", registry.ValidateParams("oracle", {{"front_layer", front_layer}}, "t", "p"));
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), d.containers, policy->posterior_options());
  Rng rng(5);
  SearchContext context(world, belief, d.target_type, rng, &d);
  for (int c = 0; c < world.num_containers(); ++c) belief.Apply(world.Step(Action::Look(c)).observation);
  policy->Reset(context);
  if (views != nullptr) *views = world.views;
  std::vector<int> plan;
  for (int k = 0; k < 3; ++k) {
    const Decision decision = policy->Choose(context);
    if (decision.status != Decision::Status::kAct) break;
    plan.push_back(decision.action.object);
    const StepResult step = world.Step(decision.action);
    EXPECT_TRUE(step.ok) << "removal " << k << ": " << step.info.refusal_text;
    belief.Apply(step.observation);
  }
  return plan;
}

// Two cans at the front (0 on the left, 1 on the right), a glass (2) behind the right can, a cup (3) behind the
// left can: by the front-layer model the left can hides the cup.
Domain CansGlassCup() {
  Domain d;
  d.containers = {ContainerGeometry{"c", {0.40, 0.40, 0.30}, 0.02}};
  d.objects.push_back({Type("can"), 0, Box3{{0.0, 0.0, 0.0}, {0.07, 0.07, 0.11}}});
  d.objects.push_back({Type("can"), 0, Box3{{0.20, 0.0, 0.0}, {0.27, 0.07, 0.11}}});
  d.objects.push_back({Type("glass"), 0, Box3{{0.20, 0.10, 0.0}, {0.27, 0.17, 0.12}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.0, 0.20, 0.0}, {0.08, 0.28, 0.10}}});
  d.target_type = Type("cup");
  return d;
}

TEST(OraclePolicyTest, WhereLooksAreRenderedItTakesOutWhatTheViewsSayRevealsTheTarget) {
  const Domain d = CansGlassCup();
  // Seen from the side: the cup shows once the right can is gone.
  const auto diagonal = [](int, const std::set<int>& removed) {
    std::vector<int> view;
    for (int o : {0, 1, 2}) {
      if (!removed.count(o)) view.push_back(o);
    }
    if (removed.count(1)) view.push_back(3);
    return view;
  };
  EXPECT_EQ(OraclePlan(d, diagonal, false).front(), 1);
  // The front-layer model, asked for or where the world renders nothing, takes the left can.
  EXPECT_EQ(OraclePlan(d, diagonal, true).front(), 0);
  // The cup shows only once the right can and the glass behind it are gone: two removals, the can first although
  // the glass is in view from the start (the can stands in front of it), never the left can.
  int views = 0;
  const auto deep = [](int, const std::set<int>& removed) {
    std::vector<int> view;
    for (int o : {0, 1, 2}) {
      if (!removed.count(o)) view.push_back(o);
    }
    if (removed.count(1) && removed.count(2)) view.push_back(3);
    return view;
  };
  const std::vector<int> plan = OraclePlan(d, deep, false, &views);
  ASSERT_GE(plan.size(), 2u);
  EXPECT_EQ(plan[0], 1);
  EXPECT_EQ(plan[1], 2);
  // Breadth first over sets: {}, {0}, {1}, then {0,1}, {1,2} ({1,0} is {0,1}); {1,2} shows the cup.
  EXPECT_EQ(views, 5);
  // An object the views never show is never planned: with the glass hidden until the can goes, the same plan.
  const auto hidden_glass = [](int, const std::set<int>& removed) {
    std::vector<int> view;
    for (int o : {0, 1}) {
      if (!removed.count(o)) view.push_back(o);
    }
    if (removed.count(1) && !removed.count(2)) view.push_back(2);
    if (removed.count(1) && removed.count(2)) view.push_back(3);
    return view;
  };
  const std::vector<int> hidden_plan = OraclePlan(d, hidden_glass, false);
  ASSERT_GE(hidden_plan.size(), 2u);
  EXPECT_EQ(hidden_plan[0], 1);
  EXPECT_EQ(hidden_plan[1], 2);
}

// Two glasses in front of a deep shadow hiding the cup, a bowl against the back wall (nothing can be behind it).
Domain GlassesBeforeAShadowAndABowl() {
  Domain d;
  d.containers = {ContainerGeometry{"c", {0.40, 0.34, 0.30}, 0.02}};
  d.objects.push_back({Type("glass"), 0, Box3{{0.0, 0.0, 0.0}, {0.07, 0.07, 0.12}}});
  d.objects.push_back({Type("glass"), 0, Box3{{0.07, 0.0, 0.0}, {0.14, 0.07, 0.12}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.02, 0.20, 0.0}, {0.10, 0.28, 0.10}}});
  d.objects.push_back({Type("bowl"), 0, Box3{{0.22, 0.18, 0.0}, {0.38, 0.34, 0.08}}});
  d.target_type = Type("cup");
  return d;
}

TEST(RevealPoliciesTest, TakeOutTheObjectThatCanHideTheTarget) {
  const Domain d = GlassesBeforeAShadowAndABowl();
  for (const char* policy : {"expected-cost", "info-gain"}) {
    Harness h(d, policy, 3);
    const Action a = h.Choose();
    ASSERT_EQ(a.kind, Action::Kind::kRemove) << policy;
    EXPECT_NE(a.object, 3) << policy << " chose the bowl, behind which nothing fits";
    EXPECT_EQ(h.Run().size(), 1u) << policy;
  }
}

// A world that reports a high price for one object: cost-aware policies must plan with the world's real costs.
class PricedWorld final : public World {
 public:
  PricedWorld(ShelfWorld& inner, int expensive, double price) : inner_(inner), expensive_(expensive), price_(price) {}
  int num_containers() const override { return inner_.num_containers(); }
  const ContainerGeometry& container(int c) const override { return inner_.container(c); }
  double ActionCost(const Action& a) const override {
    return a.kind == Action::Kind::kRemove && a.object == expensive_ ? price_ : inner_.ActionCost(a);
  }
  StepResult Step(const Action& a) override {
    StepResult r = inner_.Step(a);
    if (r.ok) r.cost = ActionCost(a);
    return r;
  }
  void Reset(uint64_t seed) override { inner_.Reset(seed); }
  std::vector<int> RemovableObjects(int c) const override { return inner_.RemovableObjects(c); }
  std::vector<int> ObjectsInView(int c) override { return inner_.ObjectsInView(c); }

 private:
  ShelfWorld& inner_;
  int expensive_;
  double price_;
};

// A policy's first decision in `world` (domain d), after one look into container 0.
Action FirstChoice(const std::string& name, World& world, const Domain& d) {
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  const auto policy = registry.Create(name, registry.ValidateParams(name, nullptr, "t", "p"));
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), d.containers, policy->posterior_options());
  Rng rng(5);
  SearchContext context(world, belief, d.target_type, rng);
  belief.Apply(world.Step(Action::Look(0)).observation);
  policy->Reset(context);
  return policy->Choose(context).action;
}

TEST(ExpectedCostPolicyTest, UsesTheCostsTheWorldReports) {
  // Two glasses in front of the same deep shadow; either may uncover the cup behind them.
  Domain d;
  d.containers = {ContainerGeometry{"c", {0.40, 0.34, 0.30}, 0.02}};
  d.objects.push_back({Type("glass"), 0, Box3{{0.0, 0.0, 0.0}, {0.07, 0.07, 0.12}}});
  d.objects.push_back({Type("glass"), 0, Box3{{0.07, 0.0, 0.0}, {0.14, 0.07, 0.12}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.03, 0.20, 0.0}, {0.11, 0.28, 0.10}}});
  d.target_type = Type("cup");
  auto first_choice = [&](int expensive, double price) {
    ShelfWorld shelf(d, ShelfWorldOptions{});
    PricedWorld world(shelf, expensive, price);
    return FirstChoice("expected-cost", world, d).object;
  };
  const int unit_choice = first_choice(-1, 1.0);
  ASSERT_TRUE(unit_choice == 0 || unit_choice == 1);
  // Price the preferred glass at 50 units: the other one, nearly as revealing, is now the better buy.
  EXPECT_EQ(first_choice(unit_choice, 50.0), 1 - unit_choice);
}

// A world that notes which removals a policy asked the price of (an arm plan each, in the pr2-arm world).
class CostCountingWorld final : public World {
 public:
  explicit CostCountingWorld(ShelfWorld& inner) : inner_(inner) {}
  int num_containers() const override { return inner_.num_containers(); }
  const ContainerGeometry& container(int c) const override { return inner_.container(c); }
  double ActionCost(const Action& a) const override {
    if (a.kind == Action::Kind::kRemove) asked.insert(a.object);
    return inner_.ActionCost(a);
  }
  StepResult Step(const Action& a) override { return inner_.Step(a); }
  void Reset(uint64_t seed) override { inner_.Reset(seed); }
  std::vector<int> RemovableObjects(int c) const override { return inner_.RemovableObjects(c); }
  std::vector<int> ObjectsInView(int c) override { return inner_.ObjectsInView(c); }
  mutable std::set<int> asked;

 private:
  ShelfWorld& inner_;
};

// A removal that can reveal nothing scores 0 at any price, so the reveal policies do not ask for its price: in the
// pr2-arm world each price is an arm plan. The bowl against the back wall is removable but hides nothing.
TEST(RevealPoliciesTest, AskThePriceOnlyOfRemovalsThatCanReveal) {
  const Domain d = GlassesBeforeAShadowAndABowl();
  for (const char* name : {"expected-cost", "info-gain"}) {
    ShelfWorld shelf(d, ShelfWorldOptions{});
    CostCountingWorld world(shelf);
    const Action a = FirstChoice(name, world, d);
    const std::vector<int> removable = world.RemovableObjects(0);  // after the look: seen objects only
    ASSERT_NE(std::find(removable.begin(), removable.end(), 3), removable.end()) << "the bowl can be taken out";
    EXPECT_TRUE(world.asked.count(a.object)) << name << " chose " << a.object << " without its price";
    EXPECT_FALSE(world.asked.count(3)) << name << " asked the price of the bowl, which can reveal nothing";
    EXPECT_GE(world.asked.size(), 1u);
  }
}

TEST(PolicyRegistryTest, ParametersAreTypedAndRanged) {
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  EXPECT_EQ(registry.ValidateParams("sim-geom", nlohmann::json{{"samples", 50}}, "s.json", "policies[2].params")
                .Int("samples"),
            50);
  EXPECT_EQ(registry.ValidateParams("sim-geom", nullptr, "s.json", "p").Int("samples"), 300);
  // Ranges as people write them (they were printed with %f: [10.000000, 100000.000000]).
  const PolicyInfo* sim_geom = registry.Find("sim-geom");
  const auto samples = std::find_if(sim_geom->params.begin(), sim_geom->params.end(),
                                    [](const ParamSpec& p) { return p.name == "samples"; });
  ASSERT_NE(samples, sim_geom->params.end());
  testing::ExpectInputError([&] { registry.ValidateParams("sim-geom", {{"samples", 5}}, "s.json", "p"); },
                            {"s.json", "p.samples", fmt::format("5 is out of range [{:g}, {:g}]", samples->min, samples->max)});
  testing::ExpectInputError([&] { registry.ValidateParams("sim-geom", {{"samples", 0.5}}, "s.json", "p"); },
                            {"p.samples", "expected an integer, not 0.5"});
  // A whole number written as a float is that integer.
  EXPECT_EQ(registry.ValidateParams("sim-geom", nlohmann::json::parse(R"({"samples": 300.0})"), "s.json", "p").Int("samples"),
            300);
  testing::ExpectInputError([&] { registry.ValidateParams("sim", {{"temperature", 1}}, "s.json", "p"); },
                            {"p.temperature", "policy 'sim' has no parameter 'temperature' (it has: "});
  testing::ExpectInputError([&] { registry.ValidateParams("systematic", {{"x", 1}}, "s.json", "p"); },
                            {"p.x", "(it takes none)"});
  testing::ExpectInputError([&] { registry.Require("greedy", "s.json", "policies[0].name"); },
                            {"s.json", "policies[0].name", "unknown policy 'greedy'", "sim-geom",
                             "a policy from a plugin needs --plugin FILE.so"});
  testing::ExpectInputError([&] { RegisterBuiltinPolicies(registry); }, {"systematic", "duplicate"});
}

}  // namespace
}  // namespace rummage
