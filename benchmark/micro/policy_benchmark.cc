// Decisions per second of the policies that search the model, at their default settings, on domains of the paper's
// generator right after the first looks. Each iteration builds a fresh world and belief (not timed) and times one
// Choose, the container estimates it needs included, so the numbers are what a trial's first decision costs.
//  - BM_PolicyDecision/<policy>: expected-cost, info-gain and lookahead (its default: 128 particles, depth 2);
//  - BM_LookaheadBudget/<ms>: the lookahead with particles enough for seconds and a planning budget of <ms>
//    (SearchContext::planning_budget_s): its time per decision is the budget plus the estimates it starts from.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "benchmark/micro/kitchen_fixture.h"
#include "env/kitchen_domains.h"
#include "env/search_task.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "planners/policy_registry.h"

namespace rummage::bench {
namespace {

const std::vector<Domain>& Domains() {
  static const std::vector<Domain> domains = [] {
    const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "bench");
    std::vector<Domain> out;
    for (uint64_t i = 0; i < 16; ++i) out.push_back(generator.Generate(2013, i, static_cast<int>(*KitchenCatalog().Find("cup"))));
    return out;
  }();
  return domains;
}

std::unique_ptr<Policy> MakePolicy(const std::string& name, const nlohmann::json& params) {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    RegisterBuiltinPolicies(r);
    return r;
  }();
  return registry.Create(name, registry.ValidateParams(name, params, "benchmark", "params"));
}

void TimeFirstDecisions(benchmark::State& state, const std::string& name, const nlohmann::json& params,
                        double budget_s) {
  size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Domain& domain = Domains()[i % Domains().size()];
    std::unique_ptr<Policy> policy = MakePolicy(name, params);
    ShelfWorld world(domain, ShelfWorldOptions{});
    SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
    Rng rng(i++);
    EpisodeOptions options;
    options.planning_budget_s = budget_s;
    options.ground_truth = &domain;
    Episode episode(world, belief, SearchTask(domain.target_type, &domain), rng, options, false, nullptr);
    policy->Reset(episode.context());
    state.ResumeTiming();
    benchmark::DoNotOptimize(policy->Choose(episode.context()));
  }
  state.counters["decisions_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PolicyDecision(benchmark::State& state, const std::string& name) {
  TimeFirstDecisions(state, name, nlohmann::json::object(), std::numeric_limits<double>::infinity());
}
BENCHMARK_CAPTURE(BM_PolicyDecision, expected_cost, std::string("expected-cost"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PolicyDecision, info_gain, std::string("info-gain"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PolicyDecision, lookahead, std::string("lookahead"))->Unit(benchmark::kMillisecond);

void BM_LookaheadBudget(benchmark::State& state) {
  TimeFirstDecisions(state, "lookahead", {{"simulations", 100000}}, static_cast<double>(state.range(0)) / 1000.0);
}
BENCHMARK(BM_LookaheadBudget)->Arg(5)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rummage::bench
