// MuJoCo world throughput, each next to its bare baseline on the same scene:
//  - observation (one perception pass, detections, point cloud, clipped octree insertion), the old two-pass
//    observation, and the perception pass alone, vs mjr_render + mjr_readPixels of the same view;
//  - the world's physics steps vs a bare mj_step loop.
#include <benchmark/benchmark.h>

#include <chrono>

#include "benchmark/micro/kitchen_fixture.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/urdf_to_mjcf.h"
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
  const MjModelPtr model = LoadMjcfString(DomainToMjcf(BenchDomain(), KitchenObjects(), {width, height, "", {}, 0, {}}), "bench");
  const MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), width, height);
  for (auto _ : state) renderer.RenderRaw(data.get(), 0);
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " mjr_render + mjr_readPixels");
}
BENCHMARK(BM_RenderBare)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

MujocoWorldOptions Options(int width) {
  MujocoWorldOptions options;
  options.width = width;
  options.height = width * 3 / 4;
  return options;
}

// A world looking into container 0 (fixed camera), with what the benchmarks below need to redo parts of the look.
struct LookAtContainer0 {
  explicit LookAtContainer0(int width)
      : options(Options(width)), world(BenchDomain(), KitchenCatalog(), KitchenObjects(), options),
        camera(world.ViewCamera(0)), sighting(world.Step(Action::Look(0)).observation.clouds.front()),
        hidden(world.GeomsHiddenFromLook(0)) {}
  // The frame's depth as points in container 0's frame, as the world's look makes them.
  std::vector<Eigen::Vector3d> Cloud(const Frame& frame) const {
    std::vector<Eigen::Vector3d> points =
        DepthToWorldPoints(frame, world.model(), world.data(), camera, options.cloud_stride);
    for (Eigen::Vector3d& p : points) p -= world.ContainerOrigin(0);
    return points;
  }
  std::string Label(const char* what) const {
    return std::to_string(options.width) + "x" + std::to_string(options.height) + " " + what;
  }

  MujocoWorldOptions options;
  MujocoWorld world;
  int camera;
  PointCloudSighting sighting;  // of the look: the sensor origin and range in the container frame
  std::vector<uint8_t> hidden;
};

// What a look costs the world, in one pass (segmentation with its depth, the looked-at cupboard's objects only),
// and the octree update with rays clipped to the container: compare with BM_RenderBare at the same size.
void BM_Observation(benchmark::State& state) {
  Egl();
  LookAtContainer0 look(static_cast<int>(state.range(0)));
  size_t points = 0;
  for (auto _ : state) {
    look.world.Reset(0);
    const PointCloudSighting cloud = look.world.Step(Action::Look(0)).observation.clouds.front();
    UnobservedSpace space(look.world.container(0));
    space.InsertPointCloud(cloud.points, cloud.origin, cloud.max_range);
    points += cloud.points.size();
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
  state.SetLabel(look.Label("one pass+detections+cloud+clipped octree"));
}
BENCHMARK(BM_Observation)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

// The observation as it was before: colour pass and segmentation pass of the whole scene (multisampled, as the
// model says), OctoMap's insertPointCloud over whole rays.
void BM_ObservationTwoPass(benchmark::State& state) {
  Egl();
  LookAtContainer0 look(static_cast<int>(state.range(0)));
  OffscreenRenderer renderer(look.world.model(), look.options.width, look.options.height);
  Frame frame;
  for (auto _ : state) {
    renderer.Render(look.world.data(), look.camera, &frame);
    benchmark::DoNotOptimize(DetectGeoms(frame, look.options.min_pixels));
    UnobservedSpace space(look.world.container(0));
    space.InsertPointCloudUnclipped(look.Cloud(frame), look.sighting.origin, look.sighting.max_range);
  }
  state.SetLabel(look.Label("colour+segmentation passes+whole rays"));
}
BENCHMARK(BM_ObservationTwoPass)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

// The perception pass alone (read back and converted to depth and segmentation), the looked-at cupboard's objects
// only: compare with BM_RenderBare, a default-flags colour render of the same view.
void BM_PerceptionPass(benchmark::State& state) {
  Egl();
  LookAtContainer0 look(static_cast<int>(state.range(0)));
  OffscreenRenderer renderer(look.world.model(), look.options.width, look.options.height,
                             OffscreenRenderer::Buffers::kPerception);
  Frame frame;
  for (auto _ : state) renderer.RenderPerception(look.world.data(), look.camera, &frame, &look.hidden);
  state.SetLabel(look.Label("segmentation pass + depth"));
}
BENCHMARK(BM_PerceptionPass)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

// Where an observation's time goes, stage by stage (mean milliseconds per look as counters).
void BM_ObservationStages(benchmark::State& state) {
  Egl();
  LookAtContainer0 look(static_cast<int>(state.range(0)));
  OffscreenRenderer renderer(look.world.model(), look.options.width, look.options.height,
                             OffscreenRenderer::Buffers::kPerception);
  Frame frame;
  double stage_ms[4] = {0, 0, 0, 0};
  const auto timed = [&](int stage, const auto& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    stage_ms[stage] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  for (auto _ : state) {
    timed(0, [&] { renderer.RenderPerception(look.world.data(), look.camera, &frame, &look.hidden); });
    timed(1, [&] { benchmark::DoNotOptimize(DetectGeoms(frame, look.options.min_pixels)); });
    std::vector<Eigen::Vector3d> points;
    timed(2, [&] { points = look.Cloud(frame); });
    UnobservedSpace space(look.world.container(0));
    timed(3, [&] { space.InsertPointCloud(points, look.sighting.origin, look.sighting.max_range); });
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pass_ms"] = stage_ms[0] / n;
  state.counters["detect_ms"] = stage_ms[1] / n;
  state.counters["cloud_ms"] = stage_ms[2] / n;
  state.counters["octree_ms"] = stage_ms[3] / n;
}
BENCHMARK(BM_ObservationStages)->Arg(320)->Unit(benchmark::kMillisecond)->UseRealTime();

// Building a world for a domain (scene compilation, mjData, the perception renderer), with the PR2: once per
// (domain, target) and hidden-target redraw.
MujocoWorldOptions Pr2Options() {
  MujocoWorldOptions options;
  options.robot_urdf = RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2.urdf";
  options.robot_extras = RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2_mjcf.json";
  options.robot_mjcf = UrdfToMjcf(options.robot_urdf, options.robot_extras);
  return options;
}

void BM_WorldCreate(benchmark::State& state) {
  Egl();
  const MujocoWorldOptions options = Pr2Options();
  for (auto _ : state) MujocoWorld world(BenchDomain(), KitchenCatalog(), KitchenObjects(), options);
}
BENCHMARK(BM_WorldCreate)->Unit(benchmark::kMillisecond)->UseRealTime();

// The view-only world the hidden-target check builds for every draw (no physics memory).
void BM_WorldCreateViewOnly(benchmark::State& state) {
  Egl();
  const MujocoWorldOptions options = Pr2Options();
  for (auto _ : state) {
    MujocoWorld world(BenchDomain(), KitchenCatalog(), KitchenObjects(), options, MujocoWorld::Use::kViewOnly);
  }
}
BENCHMARK(BM_WorldCreateViewOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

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
