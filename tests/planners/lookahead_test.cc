// The lookahead policy (planners/policies/lookahead_policy.cc): with the truth as its only particle it is as good
// as the oracle, it repeats by seed, it keeps to a budget however many particles it is given, and its parameters
// are typed and ranged. (Its decisions per second and its budget are measured by benchmark/micro/policy_benchmark.cc.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <memory>
#include <string>

#include "env/kitchen_domains.h"
#include "env/search_task.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "planners/policies/particle_world.h"
#include "planners/policy_registry.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenPrior;

const PolicyRegistry& Registry() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    RegisterBuiltinPolicies(r);
    return r;
  }();
  return registry;
}

EpisodeResult RunOn(const Domain& domain, const std::string& name, const nlohmann::json& params, uint64_t seed,
                    double budget_s = std::numeric_limits<double>::infinity()) {
  const std::unique_ptr<Policy> policy = Registry().Create(name, Registry().ValidateParams(name, params, "test", "params"));
  ShelfWorld world(domain, ShelfWorldOptions{});
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
  Rng rng(seed);
  EpisodeOptions options;
  options.ground_truth = &domain;
  options.planning_budget_s = budget_s;
  return RunEpisode(world, *policy, belief, SearchTask(domain.target_type, &domain), rng, options);
}

std::vector<Domain> PaperDomains(int count) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  std::vector<Domain> domains;
  for (int i = 0; i < count; ++i) {
    const char* target = i % 2 ? "pot" : "cup";
    domains.push_back(generator.Generate(7, static_cast<uint64_t>(i), testing::KitchenType(target)));
  }
  return domains;
}

TEST(LookaheadTest, WithTheTruthAsItsOnlyParticleItMovesAsFewItemsAsTheOracle) {
  // With the rollout's leaves, the hindsight's, and the belief's mix of both (the default).
  for (double hindsight : {0.0, 1.0, -1.0}) {
    const nlohmann::json truth = {{"truth_particle", true}, {"depth", 3}, {"simulations", 200}, {"hindsight", hindsight}};
    size_t lookahead_items = 0, oracle_items = 0;
    for (const Domain& domain : PaperDomains(16)) {
      const EpisodeResult oracle = RunOn(domain, "oracle", nullptr, 1);
      const EpisodeResult lookahead = RunOn(domain, "lookahead", truth, 1);
      ASSERT_EQ(oracle.status, EpisodeStatus::kFound);
      ASSERT_EQ(lookahead.status, EpisodeStatus::kFound) << lookahead.detail;
      EXPECT_EQ(lookahead.removals.size(), oracle.removals.size()) << "hindsight " << hindsight;
      lookahead_items += lookahead.removals.size();
      oracle_items += oracle.removals.size();
    }
    EXPECT_EQ(lookahead_items, oracle_items);
  }
}

// The hindsight value of a leaf against an independent count: with the truth's contents, unit costs and the first
// looks' objects seen, the cheapest view of a target over the containers is the oracle's number of removals.
TEST(LookaheadTest, TheCheapestViewInTheTruthIsTheOraclesPlan) {
  for (const Domain& domain : PaperDomains(30)) {
    ShelfWorld world(domain, ShelfWorldOptions{});
    double cheapest = std::numeric_limits<double>::infinity();
    for (int c = 0; c < world.num_containers(); ++c) {
      const std::vector<int> in_view = world.ObjectsInView(c);
      std::vector<ParticleObject> objects;
      for (int id : domain.ObjectsIn(c)) {
        const bool seen = std::find(in_view.begin(), in_view.end(), id) != in_view.end();
        objects.push_back({domain.objects[static_cast<size_t>(id)].box, domain.objects[static_cast<size_t>(id)].type, id,
                           1.0, seen, false});
      }
      cheapest = std::min(cheapest, ParticleContainer(domain.containers[static_cast<size_t>(c)], objects)
                                        .CheapestViewCost(domain.target_type));
    }
    const EpisodeResult oracle = RunOn(domain, "oracle", nullptr, 1);
    ASSERT_EQ(oracle.status, EpisodeStatus::kFound);
    EXPECT_EQ(cheapest, static_cast<double>(oracle.removals.size()));
  }
}

TEST(LookaheadTest, TheSameSeedGivesTheSameSearch) {
  for (const Domain& domain : PaperDomains(4)) {
    const EpisodeResult a = RunOn(domain, "lookahead", {{"simulations", 16}}, 11);
    const EpisodeResult b = RunOn(domain, "lookahead", {{"simulations", 16}}, 11);
    ASSERT_EQ(a.status, EpisodeStatus::kFound) << a.detail;
    ASSERT_EQ(a.removals.size(), b.removals.size());
    for (size_t i = 0; i < a.removals.size(); ++i) EXPECT_EQ(a.removals[i].object, b.removals[i].object);
  }
}

// A budget far below one particle's work still yields a removal the world carries out (one particle, the best
// first removal so far), and the episode finds the target.
TEST(LookaheadTest, AnExhaustedBudgetStillGivesAValidRemoval) {
  for (const Domain& domain : PaperDomains(4)) {
    const EpisodeResult run = RunOn(domain, "lookahead", {{"simulations", 100000}}, 3, 1e-9);
    EXPECT_EQ(run.status, EpisodeStatus::kFound) << run.detail;
    EXPECT_EQ(run.refusals, 0);
  }
}

TEST(LookaheadTest, ParametersAreTypedAndRanged) {
  const auto refused = [](const nlohmann::json& params, const char* fragment) {
    testing::ExpectInputError([&] { Registry().ValidateParams("lookahead", params, "suite.json", "policies[0].params"); },
                              {"suite.json", fragment});
  };
  refused({{"simulations", 0}}, "simulations");
  refused({{"depth", 21}}, "depth");
  refused({{"discount", 0.3}}, "discount");
  refused({{"exploration", -1}}, "exploration");
  refused({{"depth", 1.5}}, "depth");
  refused({{"particles", 3}}, "particles");
  EXPECT_NO_THROW(Registry().ValidateParams("lookahead", {{"depth", 1}, {"discount", 0.9}}, "suite.json", "p"));
}

}  // namespace
}  // namespace rummage
