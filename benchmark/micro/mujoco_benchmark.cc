// MuJoCo world throughput, each next to its bare baseline on the same scene:
//  - observation (render colour + depth + segmentation, point cloud, octree insertion) vs mjr_render + mjr_readPixels;
//  - the world's physics steps vs a bare mj_step loop.
#include <benchmark/benchmark.h>

#include "benchmark/micro/kitchen_fixture.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/scene_mjcf.h"
#include "inference/unobserved_space.h"

namespace rummage::bench {
namespace {

EglContext& Egl() {
  static std::unique_ptr<EglContext> egl = EglContext::Create();
  return *egl;
}

const ObjectLibrary& KitchenObjects() {
  static const ObjectLibrary objects = ObjectLibrary::Load(KitchenCatalog(), "catalog.json");
  return objects;
}

const Domain& BenchDomain() {
  static const Domain domain = [] {
    const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "bench");
    return generator.Generate(2013, 1, static_cast<int>(*KitchenCatalog().Find("cup")));
  }();
  return domain;
}

void BM_RenderBare(benchmark::State& state) {
  Egl();
  const int width = static_cast<int>(state.range(0)), height = width * 3 / 4;
  const MjModelPtr model = LoadMjcfString(DomainToMjcf(BenchDomain(), KitchenObjects(), {width, height, ""}), "bench");
  const MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), width, height);
  for (auto _ : state) renderer.RenderRaw(data.get(), 0);
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " mjr_render + mjr_readPixels");
}
BENCHMARK(BM_RenderBare)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Observation(benchmark::State& state) {
  Egl();
  const int width = static_cast<int>(state.range(0)), height = width * 3 / 4;
  MujocoWorldOptions options;
  options.width = width;
  options.height = height;
  MujocoWorld world(BenchDomain(), KitchenCatalog(), KitchenObjects(), options);
  size_t points = 0;
  for (auto _ : state) {
    world.Reset(0);
    const StepResult look = world.Step(Action::Look(0));
    const PointCloudSighting& cloud = look.observation.clouds.front();
    UnobservedSpace space(world.container(0));
    space.InsertPointCloud(cloud.points, cloud.origin, cloud.max_range);
    points += cloud.points.size();
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " depth+segmentation+cloud+octree");
}
BENCHMARK(BM_Observation)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StepBare(benchmark::State& state) {
  const MjModelPtr model = LoadMjcfString(DomainToMjcf(BenchDomain(), KitchenObjects()), "bench");
  const MjDataPtr data(mj_makeData(model.get()));
  for (auto _ : state) mj_step(model.get(), data.get());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StepBare);

void BM_StepWorld(benchmark::State& state) {
  Egl();
  MujocoWorld world(BenchDomain(), KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  for (auto _ : state) world.Simulate(1);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StepWorld);

}  // namespace
}  // namespace rummage::bench
