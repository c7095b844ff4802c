// Posterior sampler throughput for T = 9: proposals per second and effective samples per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "benchmark/micro/kitchen_fixture.h"
#include "inference/posterior_mode.h"
#include "inference/posterior_sampler.h"

namespace rummage::bench {
namespace {

// The Metropolis-Hastings chain alone (mode given, no diagnostics): one item = one proposal. Effective samples
// per second = proposals per second x ESS / N, with the ESS of one chain of the same length measured outside the
// timed loop (computing the ESS is a diagnostic, not part of sampling).
void BM_PosteriorChain(benchmark::State& state) {
  const CompositionPrior& prior = KitchenPrior();
  const Eigen::VectorXd counts = KitchenCounts();
  PosteriorOptions options;
  options.num_samples = static_cast<int>(state.range(0));
  options.burn_in = 0;
  options.compute_ess = false;
  const PosteriorSampler sampler(prior, options);
  const PosteriorMode mode = FindPosteriorMode(prior, counts);
  Rng rng(1);
  double acceptance = 0.0;
  for (auto _ : state) {
    const PosteriorSamples samples = sampler.SampleWithProposal(counts, mode, rng);
    acceptance += samples.acceptance_rate;
    benchmark::DoNotOptimize(samples.theta.data());
  }
  PosteriorOptions with_ess = options;
  with_ess.compute_ess = true;
  Rng ess_rng(2);
  const double ess_fraction =
      PosteriorSampler(prior, with_ess).SampleWithProposal(counts, mode, ess_rng).ess / options.num_samples;
  const double proposals = static_cast<double>(state.iterations()) * options.num_samples;
  state.SetItemsProcessed(static_cast<int64_t>(proposals));
  state.counters["proposals_per_second"] = benchmark::Counter(proposals, benchmark::Counter::kIsRate);
  state.counters["effective_samples_per_second"] =
      benchmark::Counter(proposals * ess_fraction, benchmark::Counter::kIsRate);
  state.counters["ess_fraction"] = ess_fraction;
  state.counters["acceptance"] = acceptance / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PosteriorChain)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// The reference that tracking divides by (scripts/bench_track.py ci): scalar exp, log and multiply-adds of the
// chain's shape (8 free log-ratios, 1000 steps), in code that is not Rummage's. The chain's time over this one's, in
// the same run, measures Rummage's code and not how fast or how loaded the machine is.
void BM_ReferenceScalarMath(benchmark::State& state) {
  std::vector<double> eta(8);
  for (size_t i = 0; i < eta.size(); ++i) eta[i] = 0.1 * static_cast<double>(i) - 0.4;
  for (auto _ : state) {
    double total = 0.0;
    for (int step = 0; step < 1000; ++step) {
      double sum = 1.0, linear = 0.0;
      for (size_t i = 0; i < eta.size(); ++i) {
        const double v = eta[i] + 1e-6 * step;
        sum += std::exp(v);
        linear += static_cast<double>(i + 1) * v;
      }
      total += linear - 9.0 * std::log(sum);
    }
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_ReferenceScalarMath)->Unit(benchmark::kMicrosecond);

// The whole posterior for new counts: Ceres mode, Hessian, 1000 kept samples after 100 burn-in, and the ESS.
void BM_PosteriorFull(benchmark::State& state) {
  const CompositionPrior& prior = KitchenPrior();
  const Eigen::VectorXd counts = KitchenCounts();
  const PosteriorSampler sampler(prior, PosteriorOptions{});
  Rng rng(2);
  double ess = 0.0;
  for (auto _ : state) {
    const PosteriorSamples samples = sampler.Sample(counts, rng);
    ess += samples.ess;
    benchmark::DoNotOptimize(samples.theta.data());
  }
  state.counters["effective_samples_per_second"] = benchmark::Counter(ess, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PosteriorFull)->Unit(benchmark::kMicrosecond);

// Ceres mode finding, cold (from mu) and warm (from the mode before the latest observation).
void BM_PosteriorMode(benchmark::State& state) {
  const CompositionPrior& prior = KitchenPrior();
  const Eigen::VectorXd before = KitchenCounts();
  Eigen::VectorXd after = before;
  after[0] += 1;
  const PosteriorMode previous = FindPosteriorMode(prior, before);
  const bool warm = state.range(0) == 1;
  int iterations = 0;
  for (auto _ : state) {
    const PosteriorMode mode = FindPosteriorMode(prior, after, warm ? &previous.eta : nullptr);
    iterations += mode.iterations;
    benchmark::DoNotOptimize(mode.eta.data());
  }
  state.SetLabel(warm ? "warm start" : "cold start");
  state.counters["ceres_iterations"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PosteriorMode)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rummage::bench
