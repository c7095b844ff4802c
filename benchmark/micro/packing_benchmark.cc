// Packed configurations per second on an 80 x 40 x 40 cm shelf at 1 cm resolution, ~10 objects each:
// the precomputed bit-row Packer against the straightforward ReferencePacker that asks the octree cell by cell.
// Both run the same Algorithm-1 loop on the same type draws, so the ratio isolates the packer.
#include <benchmark/benchmark.h>

#include "benchmark/micro/kitchen_fixture.h"
#include "core/random.h"
#include "inference/packing.h"
#include "inference/reference_packer.h"
#include "inference/unobserved_space.h"

namespace rummage::bench {
namespace {

// The nine kitchen types of the shipped catalog, drawn uniformly: about ten fit on the partly seen shelf.
std::vector<std::array<double, 3>> Templates() {
  std::vector<std::array<double, 3>> sizes;
  for (const ObjectType& t : KitchenCatalog().types()) sizes.push_back(t.size);
  return sizes;
}

UnobservedSpace PartlyObservedShelf() {
  UnobservedSpace space(ContainerGeometry{"shelf", {0.80, 0.40, 0.40}, 0.01});
  space.MarkFree(Box3{{0.0, 0.0, 0.0}, {0.80, 0.06, 0.40}});          // the front strip was seen empty
  space.MarkOccupied(Box3{{0.30, 0.06, 0.0}, {0.40, 0.13, 0.24}});    // a detergent bottle seen in front
  space.MarkFree(Box3{{0.0, 0.0, 0.30}, {0.80, 0.40, 0.40}});         // the top band is visible over everything
  return space;
}

template <typename PackerType>
void PackConfigurations(benchmark::State& state, PackerType& packer) {
  Rng rng(3);
  const int types = static_cast<int>(Templates().size());
  long objects = 0, configurations = 0;
  for (auto _ : state) {
    packer.Reset();
    Placement placement;
    while (packer.TryPlace(static_cast<int>(rng.Below(static_cast<uint64_t>(types))), &placement)) ++objects;
    ++configurations;
  }
  state.SetItemsProcessed(configurations);
  state.counters["configurations_per_second"] =
      benchmark::Counter(static_cast<double>(configurations), benchmark::Counter::kIsRate);
  state.counters["objects_per_configuration"] = static_cast<double>(objects) / static_cast<double>(configurations);
}

void BM_PackBitRows(benchmark::State& state) {
  const UnobservedSpace space = PartlyObservedShelf();
  const PackingSpace packing(space.ToGrid(), Templates());
  Packer packer(packing);
  PackConfigurations(state, packer);
}
BENCHMARK(BM_PackBitRows);

void BM_PackOctreeCellByCell(benchmark::State& state) {
  const UnobservedSpace space = PartlyObservedShelf();
  ReferencePacker packer(space, Templates());
  PackConfigurations(state, packer);
}
BENCHMARK(BM_PackOctreeCellByCell)->Unit(benchmark::kMicrosecond);

// The per-observation precomputation the bit-row packer pays once: octree -> dense grid -> fit rows.
void BM_PackingPrecompute(benchmark::State& state) {
  const UnobservedSpace space = PartlyObservedShelf();
  for (auto _ : state) {
    const PackingSpace packing(space.ToGrid(), Templates());
    benchmark::DoNotOptimize(packing.fit_row(0, 0));
  }
}
BENCHMARK(BM_PackingPrecompute)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rummage::bench
