// One full query: P(q in c) for all 9 types from 1000 posterior samples on a partly observed 80 x 40 x 40 cm shelf,
// from scratch (Ceres mode, MH chain, octree -> grid -> fit rows, Algorithm 1).
#include <benchmark/benchmark.h>

#include "benchmark/micro/kitchen_fixture.h"
#include "inference/container_belief.h"

namespace rummage::bench {
namespace {

void BM_FullQuery(benchmark::State& state) {
  const CompositionPrior& prior = KitchenPrior();
  const auto sizes = TemplateSizes(prior, KitchenCatalog(), "catalog");
  PosteriorOptions options;
  options.num_samples = 1000;
  const ContainerGeometry geometry{"shelf", {0.80, 0.40, 0.40}, 0.01};
  Rng rng(4);
  double hidden = 0.0;
  for (auto _ : state) {
    ContainerBelief belief(prior, sizes, geometry, options);
    belief.MarkFree(Box3{{0.0, 0.0, 0.0}, {0.80, 0.10, 0.40}});
    belief.MarkOccupied(Box3{{0.05, 0.10, 0.0}, {0.13, 0.18, 0.10}});
    belief.MarkOccupied(Box3{{0.40, 0.10, 0.0}, {0.47, 0.17, 0.12}});
    const Eigen::VectorXd counts = KitchenCounts();
    for (int t = 0; t < 9; ++t) {
      if (counts[t] > 0) belief.AddObserved(t, counts[t]);
    }
    hidden += belief.Estimate(rng).expected_hidden;
  }
  state.counters["expected_hidden"] = hidden / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FullQuery)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rummage::bench
