// The one episode loop (planners/episode.h): what observers see and in which order, how decisions, refusals,
// give-ups, budgets and failing policies end an episode, and that watching an episode changes nothing in it.
#include "benchmark/runner/belief_audit.h"
#include "planners/episode.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/kitchen_domains.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/policy_registry.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;

// A detergent carton at the front left, the target cup right behind it, a bowl at the back right.
Domain CupBehindCarton() {
  Domain d;
  d.containers.push_back(ContainerGeometry{"c", {0.40, 0.30, 0.30}, 0.02});
  d.objects.push_back({Type("detergent"), 0, Box3{{0.0, 0.0, 0.0}, {0.14, 0.10, 0.24}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.03, 0.15, 0.0}, {0.11, 0.23, 0.10}}});
  d.objects.push_back({Type("bowl"), 0, Box3{{0.20, 0.12, 0.0}, {0.36, 0.28, 0.08}}});
  d.target_type = Type("cup");
  return d;
}

// Writes every event as one line, in order.
class Transcript final : public EpisodeObserver {
 public:
  std::vector<std::string> lines;
  void OnEpisodeStart(const SearchContext&) override { lines.push_back("start"); }
  void OnDecision(const SearchContext&, const Decision& d) override {
    lines.push_back(d.status == Decision::Status::kGiveUp ? "give up" : "decide " + Describe(d.action));
  }
  void OnStep(const Action& a, const StepResult& r) override {
    lines.push_back(std::string(r.ok ? "step " : "refused ") + Describe(a));
  }
  void OnEpisodeEnd(const EpisodeResult& r) override { lines.push_back(std::string("end ") + EpisodeStatusName(r.status)); }

 private:
  static std::string Describe(const Action& a) {
    return a.kind == Action::Kind::kLook ? "look " + std::to_string(a.container) : "remove " + std::to_string(a.object);
  }
};

// A policy that plays a fixed script of decisions, then gives up; or throws what it is told to.
class ScriptedPolicy final : public Policy {
 public:
  explicit ScriptedPolicy(std::vector<Decision> script, std::function<void()> thrower = nullptr)
      : script_(std::move(script)), thrower_(std::move(thrower)) {}
  Decision Choose(SearchContext& context) override {
    refusals_seen.push_back(context.last_refusal);
    if (thrower_) thrower_();
    if (next_ < script_.size()) return script_[next_++];
    return Decision::GiveUp("script over");
  }
  std::vector<Refusal> refusals_seen;

 private:
  std::vector<Decision> script_;
  size_t next_ = 0;
  std::function<void()> thrower_;
};

struct Outcome {
  EpisodeResult result;
  std::vector<std::string> transcript;
};

Outcome RunScripted(Policy& policy, const Domain& domain, int max_removals = 200) {
  ShelfWorld world(domain, ShelfWorldOptions{});
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(1);
  EpisodeOptions options;
  options.max_removals = max_removals;
  Transcript transcript;
  Outcome run{RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, options, &transcript), {}};
  run.transcript = transcript.lines;
  return run;
}

TEST(EpisodeTest, AnObserverSeesEveryDecisionAndStepInOrder) {
  ScriptedPolicy policy({Decision::Act(Action::Remove(1)), Decision::Act(Action::Remove(0))});
  const Outcome run = RunScripted(policy, CupBehindCarton());
  EXPECT_EQ(run.transcript,
            (std::vector<std::string>{"start", "step look 0", "decide remove 1", "refused remove 1", "decide remove 0",
                                      "step remove 0", "end found"}));
  EXPECT_EQ(run.result.status, EpisodeStatus::kFound);
  EXPECT_EQ(run.result.looks, 1);
  ASSERT_EQ(run.result.removals.size(), 1u);
  EXPECT_EQ(run.result.removals[0].object, 0);
  EXPECT_EQ(run.result.refusals, 1);
  EXPECT_EQ(run.result.refusals_by_kind.at("not_seen"), 1);
  EXPECT_EQ(run.result.planning_ms.size(), 2u);
  // The policy was told why its first removal was refused.
  EXPECT_EQ(policy.refusals_seen, (std::vector<Refusal>{Refusal::kNone, Refusal::kNotSeen}));
}

// A shelf world whose Step a test world changes; everything else is the shelf world's.
class ShelfWorldWith : public World {
 public:
  explicit ShelfWorldWith(const Domain& domain) : shelf_(domain, ShelfWorldOptions{}) {}
  void Reset(uint64_t seed) override { shelf_.Reset(seed); }
  int num_containers() const override { return shelf_.num_containers(); }
  const ContainerGeometry& container(int c) const override { return shelf_.container(c); }
  StepResult Step(const Action& action) override { return shelf_.Step(action); }
  double ActionCost(const Action& action) const override { return shelf_.ActionCost(action); }
  std::vector<int> RemovableObjects(int c) const override { return shelf_.RemovableObjects(c); }
  std::vector<int> ObjectsInView(int c) override { return shelf_.ObjectsInView(c); }

 private:
  ShelfWorld shelf_;
};

// A shelf world with an arm that cannot take some objects: refuses their removal with an arm failure, each the
// given number of times (-1: always).
class ClumsyArmWorld final : public ShelfWorldWith {
 public:
  ClumsyArmWorld(const Domain& domain, std::map<int, std::pair<Refusal, int>> refuse)
      : ShelfWorldWith(domain), refuse_(std::move(refuse)) {}
  StepResult Step(const Action& action) override {
    const auto it = refuse_.find(action.object);
    if (action.kind == Action::Kind::kRemove && it != refuse_.end() && it->second.second != 0) {
      --it->second.second;
      return StepResult::Refused(it->second.first, "the arm cannot");
    }
    return ShelfWorldWith::Step(action);
  }

 private:
  std::map<int, std::pair<Refusal, int>> refuse_;
};

// Refusals count attempts; arm_refused_objects counts the objects the arm refused and never took out.
TEST(EpisodeTest, ArmRefusedObjectsCountObjectsNotAttempts) {
  const Domain domain = CupBehindCarton();
  // The bowl (2) always refused, the carton (0) refused once and then taken out, revealing the cup.
  ClumsyArmWorld world(domain, {{2, {Refusal::kNoIk, -1}}, {0, {Refusal::kNoPath, 1}}});
  ScriptedPolicy policy({Decision::Act(Action::Remove(2)), Decision::Act(Action::Remove(0)),
                         Decision::Act(Action::Remove(2)), Decision::Act(Action::Remove(0))});
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(1);
  const EpisodeResult result =
      RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{});
  EXPECT_EQ(result.status, EpisodeStatus::kFound);
  EXPECT_EQ(result.refusals, 3);
  EXPECT_EQ(result.refusals_by_kind.at("no_ik"), 2);
  EXPECT_EQ(result.refusals_by_kind.at("no_path"), 1);
  ASSERT_EQ(result.removals.size(), 1u);
  EXPECT_EQ(result.arm_refused_objects, 1);  // the bowl; the carton was taken out in the end
}

TEST(EpisodeTest, AGiveUpEndsTheEpisodeWithItsReason) {
  ScriptedPolicy policy({});
  const Outcome run = RunScripted(policy, CupBehindCarton());
  EXPECT_EQ(run.result.status, EpisodeStatus::kGaveUp);
  EXPECT_EQ(run.result.detail, "script over");
  EXPECT_EQ(run.transcript.back(), "end gave_up");
}

TEST(EpisodeTest, TheBudgetStopsAnEpisode) {
  ScriptedPolicy policy({Decision::Act(Action::Remove(2))});  // the bowl: the cup stays hidden
  const Outcome run = RunScripted(policy, CupBehindCarton(), 1);
  EXPECT_EQ(run.result.status, EpisodeStatus::kBudget);
  EXPECT_EQ(run.result.removals.size(), 1u);
}

TEST(EpisodeTest, BadOptionsAreRefusedByTheirFieldBeforeAnythingHappens) {
  ScriptedPolicy policy({});
  testing::ExpectInputError([&] { RunScripted(policy, CupBehindCarton(), 0); },
                            {"episode options", "max_removals", "at least 1"});
  EpisodeOptions options;
  options.planning_budget_s = 0.0;
  ASSERT_TRUE(options.Problem());
  EXPECT_EQ(options.Problem()->key, "planning_budget_s");
  EXPECT_FALSE(EpisodeOptions{}.Problem());
}

TEST(EpisodeTest, RefusalsInARowEndTheEpisodeAsAPolicyError) {
  ScriptedPolicy policy(std::vector<Decision>(kMaxRefusals + 5, Decision::Act(Action::Remove(99))));
  const Outcome run = RunScripted(policy, CupBehindCarton());
  EXPECT_EQ(run.result.status, EpisodeStatus::kPolicyError);
  EXPECT_EQ(run.result.refusals, kMaxRefusals);
  EXPECT_NE(run.result.detail.find("object 99 has not been seen"), std::string::npos) << run.result.detail;
}

// A policy that probes for hidden objects: it asks to remove every id below kProbedIds that it has not seen, and
// reads what the world answers (the refusal's kind and words, with the id taken out, and ActionCost), before it
// chooses among the removable objects by what it heard. If the answers depended on which hidden ids exist, so would
// its choice.
class ProbingPolicy final : public Policy {
 public:
  static constexpr int kProbedIds = 16;
  Decision Choose(SearchContext& context) override {
    if (probing_ >= 0) {  // the answer to the last probe
      std::string words = context.last_error;
      const std::string id = std::to_string(probing_);
      for (size_t at = words.find(id); at != std::string::npos; at = words.find(id)) words.replace(at, id.size(), "N");
      heard += RefusalName(context.last_refusal) + std::string(" '") + words + "' cost " +
               std::to_string(context.world.ActionCost(Action::Remove(probing_))) + "\n";
    }
    while (++probing_ < kProbedIds) {
      if (context.belief.Find(probing_) == nullptr) return Decision::Act(Action::Remove(probing_));
    }
    const std::vector<int> removable = context.RemovableObjects(0);
    if (removable.empty()) return Decision::GiveUp("nothing left");
    return Decision::Act(Action::Remove(removable[std::hash<std::string>()(heard) % removable.size()]));
  }
  std::string heard;

 private:
  int probing_ = -1;
};

// The carton's domain with two more objects hidden behind the carton: ids 3 and 4 exist in it and not in the other.
Domain CupBehindCartonWithMoreHidden() {
  Domain d = CupBehindCarton();
  d.objects.push_back({Type("spice_jar"), 0, Box3{{0.0, 0.23, 0.0}, {0.05, 0.28, 0.09}}});
  d.objects.push_back({Type("can"), 0, Box3{{0.06, 0.23, 0.0}, {0.13, 0.30, 0.11}}});
  return d;
}

// A world that answers as Rummage did before: an id past the last object is refused as no_such_object.
class LeakyWorld final : public ShelfWorldWith {
 public:
  explicit LeakyWorld(const Domain& domain) : ShelfWorldWith(domain), objects_(domain.objects.size()) {}
  StepResult Step(const Action& action) override {
    if (action.kind == Action::Kind::kRemove && action.object >= static_cast<int>(objects_)) {
      return StepResult::Refused(Refusal::kNoSuchObject, "no such object");
    }
    return ShelfWorldWith::Step(action);
  }

 private:
  size_t objects_;
};

// What the probing policy hears, and so what it does, is the same whether two more objects hide or not; the same
// policy against a world that leaks (no_such_object past the last id) hears the difference, so the probe works.
TEST(EpisodeTest, ProbingUnseenIdsRevealsNothing) {
  const auto probe = [](World& world, const Domain& domain) {
    ProbingPolicy policy;
    SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
    Rng rng(1);
    const EpisodeResult result =
        RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{}, nullptr);
    std::vector<int> removed;
    for (const EpisodeResult::Removal& r : result.removals) removed.push_back(r.object);
    return std::make_pair(policy.heard, removed);
  };
  const Domain fewer = CupBehindCarton(), more = CupBehindCartonWithMoreHidden();
  ShelfWorld fewer_world(fewer, ShelfWorldOptions{}), more_world(more, ShelfWorldOptions{});
  const auto [heard_fewer, removed_fewer] = probe(fewer_world, fewer);
  const auto [heard_more, removed_more] = probe(more_world, more);
  EXPECT_EQ(std::count(heard_fewer.begin(), heard_fewer.end(), '\n'), ProbingPolicy::kProbedIds - 2);  // 0, 2 seen
  EXPECT_EQ(heard_fewer, heard_more);
  EXPECT_NE(heard_fewer.find("not_seen 'remove: object N has not been seen' cost inf"), std::string::npos) << heard_fewer;
  ASSERT_FALSE(removed_fewer.empty());
  EXPECT_EQ(removed_fewer.front(), removed_more.front()) << "the first decision after probing";
  LeakyWorld leaky_fewer(fewer), leaky_more(more);
  EXPECT_NE(probe(leaky_fewer, fewer).first, probe(leaky_more, more).first) << "the probe cannot tell a leak";
}

TEST(EpisodeTest, LookingWithoutSeeingAnythingNewStalls) {
  ScriptedPolicy policy(std::vector<Decision>(kMaxEmptyLooks + 5, Decision::Act(Action::Look(0))));
  const Outcome run = RunScripted(policy, CupBehindCarton());
  EXPECT_EQ(run.result.status, EpisodeStatus::kStalled);
  EXPECT_EQ(run.result.looks, 1 + kMaxEmptyLooks);
}

TEST(EpisodeTest, APolicyThatThrowsEndsItsEpisodeNotTheProgram) {
  ScriptedPolicy standard({}, [] { throw std::runtime_error("out of ideas"); });
  const Outcome a = RunScripted(standard, CupBehindCarton());
  EXPECT_EQ(a.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(a.result.detail.find("out of ideas"), std::string::npos);
  ScriptedPolicy odd({}, [] { throw 42; });
  const Outcome b = RunScripted(odd, CupBehindCarton());
  EXPECT_EQ(b.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(b.result.detail.find("not a std::exception"), std::string::npos);
}

// Probabilities that cannot be recorded (not one per container, or not in [0, 1]) fail the episode, naming the field,
// before any observer sees them; good ones go through.
TEST(EpisodeTest, ADecisionWithMalformedProbabilitiesFailsTheEpisodeByName) {
  const auto run = [](Decision decision) {
    ScriptedPolicy policy({std::move(decision)});
    return RunScripted(policy, CupBehindCarton());
  };
  const Outcome two = run(Decision::Act(Action::Remove(0), {0.2, 0.3}));
  EXPECT_EQ(two.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(two.result.detail.find("has 2 values in p_target for 1 containers"), std::string::npos) << two.result.detail;
  EXPECT_EQ(std::count(two.transcript.begin(), two.transcript.end(), "decide remove 0"), 0);
  const Outcome nan = run(Decision::Act(Action::Remove(0), {std::nan("")}));
  EXPECT_EQ(nan.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(nan.result.detail.find("p_target[0] = nan, not a probability"), std::string::npos) << nan.result.detail;
  Decision one = Decision::Act(Action::Remove(0), {0.5});
  one.p_the_one = {1.5};
  const Outcome bad_one = run(one);
  EXPECT_EQ(bad_one.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(bad_one.result.detail.find("p_the_one[0] = 1.5"), std::string::npos) << bad_one.result.detail;
  const Outcome good = run(Decision::Act(Action::Remove(0), {0.5}));
  EXPECT_EQ(good.result.status, EpisodeStatus::kFound);
}

// A policy whose Reset throws fails its episode the same way.
class ThrowingReset final : public Policy {
 public:
  void Reset(SearchContext&) override { throw std::runtime_error("cannot start"); }
  Decision Choose(SearchContext&) override { return Decision::GiveUp("unreachable"); }
};

TEST(EpisodeTest, APolicyWhoseResetThrowsFailsItsEpisode) {
  ThrowingReset policy;
  const Outcome run = RunScripted(policy, CupBehindCarton());
  EXPECT_EQ(run.result.status, EpisodeStatus::kPolicyFailure);
  EXPECT_NE(run.result.detail.find("cannot start"), std::string::npos);
  EXPECT_TRUE(run.result.planning_ms.empty());
}

TEST(EpisodeTest, StatusNamesRoundTrip) {
  testing::ExpectNamesEveryValue(kEpisodeStatusNames, EpisodeStatus::kPhysicsUnstable);
  for (int i = 0; i <= static_cast<int>(EpisodeStatus::kPhysicsUnstable); ++i) {
    EpisodeStatus parsed{};
    ASSERT_TRUE(ParseEpisodeStatus(EpisodeStatusName(static_cast<EpisodeStatus>(i)), &parsed));
    EXPECT_EQ(static_cast<int>(parsed), i);
  }
  EpisodeStatus unused{};
  EXPECT_FALSE(ParseEpisodeStatus("victory", &unused));
}

// What nobody ran never reads as found (as Ceres' Solver::Summary starts as "Solve was not called").
TEST(EpisodeTest, AResultNobodyFilledInIsNotRun) {
  const EpisodeResult result;
  EXPECT_EQ(result.status, EpisodeStatus::kNotRun);
  EXPECT_STREQ(EpisodeStatusName(result.status), "not_run");
}

// An observer that reads everything a calibration record needs (the decision's probabilities, the belief).
class Reader final : public EpisodeObserver {
 public:
  size_t pairs = 0, seen = 0;
  void OnDecision(const SearchContext& context, const Decision& decision) override {
    pairs += decision.p_target.size();
    seen += context.belief.seen().size();
  }
};

TEST(EpisodeTest, WatchingAnEpisodeChangesNothingInIt) {
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  for (const char* name : {"sim", "sim-geom", "info-gain"}) {
    const Domain domain = generator.Generate(2013, 3, Type("cup"));
    const auto run = [&](EpisodeObserver* observer) {
      const auto policy = registry.Create(name, registry.ValidateParams(name, {{"samples", 60}}, "t", "p"));
      ShelfWorld world(domain, ShelfWorldOptions{});
      SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
      Rng rng(9);
      return RunEpisode(world, *policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{},
                        observer);
    };
    Reader reader;
    const EpisodeResult watched = run(&reader), alone = run(nullptr);
    EXPECT_GT(reader.pairs, 0u) << name << ": the policy reports P(target in c) with its decisions";
    ASSERT_EQ(watched.removals.size(), alone.removals.size()) << name;
    for (size_t i = 0; i < alone.removals.size(); ++i) EXPECT_EQ(watched.removals[i].object, alone.removals[i].object);
    EXPECT_EQ(watched.status, alone.status);
    EXPECT_EQ(watched.planning_ms.size(), alone.planning_ms.size());
  }
}

// The belief audit: while the cup stands hidden behind the carton, every decision lists it, with every cell of its
// true box counted once and none of them free (the shelf world's free space never reaches into a hidden box).
TEST(EpisodeTest, TheBeliefAuditCountsTheHiddenTargetsCells) {
  const Domain domain = CupBehindCarton();
  ScriptedPolicy policy({Decision::Act(Action::Look(0)), Decision::Act(Action::Remove(0)), Decision::Act(Action::Look(0))});
  ShelfWorld world(domain, ShelfWorldOptions{});
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(1);
  BeliefAudit audit(domain, domain.target_type);
  const EpisodeResult result =
      RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{}, &audit);
  EXPECT_EQ(result.status, EpisodeStatus::kFound);  // seen once the carton left: no decision after that
  ASSERT_GE(audit.decisions().size(), 2u);
  const AuditedDecision& first = audit.decisions().front();
  ASSERT_EQ(first.targets.size(), 1u);
  const HiddenTargetCells& cup = first.targets.front();
  EXPECT_EQ(cup.object, 1);
  EXPECT_EQ(cup.container, 0);
  // 8 x 8 x 10 cm at 2 cm: 4 to 5 cells across each way (whose centres the box holds), 5 high.
  EXPECT_GE(cup.columns, 16u);
  EXPECT_LE(cup.columns, 25u);
  EXPECT_EQ(cup.unknown + cup.free + cup.occupied, cup.columns * 5u);
  EXPECT_EQ(cup.free, 0u);
  EXPECT_EQ(cup.short_by_free, 0u);
  ASSERT_EQ(cup.clearance_view.size(), 15u);  // 30 cm deep, 40 cm wide
  EXPECT_EQ(cup.clearance_view.front().size(), 20u);
  size_t stars = 0;
  for (const std::string& row : cup.truth_view) stars += static_cast<size_t>(std::count(row.begin(), row.end(), '*'));
  EXPECT_EQ(stars, cup.columns);
  EXPECT_EQ(cup.truth_view[0].find('*'), std::string::npos);  // the carton's row, in front
  // A scripted policy estimates nothing, so the audit reports no posterior (it must not make one: that would draw
  // from the trial's generator); the map and the counts are the belief's own.
  EXPECT_FALSE(cup.estimated);
  EXPECT_TRUE(cup.template_fits);
  EXPECT_EQ(cup.p_given_some, 0.0);  // no probabilities given
  const int cup_type = domain.objects[1].type, carton_type = domain.objects[0].type;
  ASSERT_EQ(cup.true_counts.size(), KitchenPrior().num_types());
  EXPECT_EQ(cup.true_counts[static_cast<size_t>(cup_type)], 1);
  EXPECT_EQ(cup.true_counts[static_cast<size_t>(carton_type)], 1);
  EXPECT_EQ(cup.seen_counts[static_cast<size_t>(cup_type)], 0.0);
  for (const AuditedDecision& d : audit.decisions()) EXPECT_EQ(d.targets.size(), 1u) << "decision " << d.decision;
  const nlohmann::json json = audit.ToJson();
  EXPECT_EQ(json.size(), audit.decisions().size());
  EXPECT_EQ(json[0]["hidden_targets"][0]["unknown"].get<size_t>(), cup.unknown);
  EXPECT_TRUE(json[0]["hidden_targets"][0]["theta_target"].is_null());
  // Once the carton is out and looked past, the carton counts as seen.
  const HiddenTargetCells& later = audit.decisions()[1].targets.front();
  EXPECT_EQ(later.seen_counts[static_cast<size_t>(carton_type)], 1.0);
}

}  // namespace
}  // namespace rummage
