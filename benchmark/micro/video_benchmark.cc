// Recording cost (issue: encoding and overlays add at most 25 % over the bare render at 640 x 480), side by side on
// the same scene and the same moving object:
//  - BM_VideoFrameBare: the recorder's camera views (head + overview, side by side) rendered and read back;
//  - BM_VideoFrameRecorded: the recorder itself, one frame per physics frame: the same views, the belief panel,
//    the text, RGB -> YUV and H.264 encoding.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "benchmark/micro/kitchen_fixture.h"
#include "benchmark/video/episode_recorder.h"
#include "benchmark/video/frame_canvas.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/shelf_sim/shelf_world.h"

namespace rummage::bench {
namespace {

const Domain& VideoDomain() {
  static const Domain domain = [] {
    const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "bench");
    return generator.Generate(2013, 1, static_cast<int>(*KitchenCatalog().Find("cup")));
  }();
  return domain;
}

// The domain's MuJoCo scene, with one object sliding a millimetre per frame so that every frame differs.
class SlidingScene final : public VideoScene {
 public:
  SlidingScene(int width, int height)
      : objects_(ObjectLibrary::Load(KitchenCatalog(), std::string(RUMMAGE_SOURCE_DIR) + "/models/objects/catalog.json")) {
    SceneOptions options;
    options.offscreen_width = width;
    options.offscreen_height = height;
    model_ = LoadMjcfString(DomainToMjcf(VideoDomain(), objects_, options), "bench");
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    const int body = mj_name2id(model_.get(), mjOBJ_BODY, "object_0");
    qpos_ = model_->jnt_qposadr[model_->body_jntadr[body]];
  }
  const mjModel* model() const override { return model_.get(); }
  const mjData* data() const override { return data_.get(); }
  int ViewCamera(int container) const override { return container; }
  void Move() {
    data_->qpos[qpos_ + 1] -= 0.001;
    data_->time += 1.0 / 30.0;
    mj_kinematics(model_.get(), data_.get());
    mj_camlight(model_.get(), data_.get());
  }

 private:
  ObjectLibrary objects_;
  MjModelPtr model_;
  MjDataPtr data_;
  int qpos_ = 0;
};

void EnsureEgl() { EnsureThreadEglContext(); }

void BM_VideoFrameBare(benchmark::State& state) {
  EnsureEgl();
  const int width = static_cast<int>(state.range(0)), height = width * 3 / 4;
  SlidingScene scene(width, height);
  FrameCanvas canvas(scene.model(), width, height);
  // The recorder's views: the same rectangles and cameras.
  const RecorderLayout layout =
      RecorderLayout::Make(width, height, RecorderCameras::kBoth, VideoDomain().containers, canvas.text_height());
  const mjrRect& right = layout.views.back();
  const mjvCamera overview = OverviewCamera(scene.model(), scene.data(), static_cast<double>(right.width) / right.height);
  for (auto _ : state) {
    scene.Move();
    canvas.DrawView(scene.data(), FixedCamera(scene.ViewCamera(0)), layout.views.front());
    canvas.DrawView(scene.data(), overview, right);
    benchmark::DoNotOptimize(canvas.Read().data());
  }
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " head+overview render + readPixels");
}
BENCHMARK(BM_VideoFrameBare)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VideoFrameRecorded(benchmark::State& state) {
  EnsureEgl();
  const int width = static_cast<int>(state.range(0)), height = width * 3 / 4;
  SlidingScene scene(width, height);
  ShelfWorld world(VideoDomain(), ShelfWorldOptions{});
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), VideoDomain().containers, PosteriorOptions{});
  belief.Apply(world.Step(Action::Look(0)).observation);  // a partly observed container on the panel
  Rng rng(1);
  SearchContext context(world, belief, 0, rng);
  RecorderOptions options;
  options.video.width = width;
  options.video.height = height;
  const std::string path = (std::filesystem::temp_directory_path() / "rummage-bench-video.mp4").string();
  int64_t frames = 0;
  {
    EpisodeRecorder recorder(scene, KitchenCatalog(), options, path);
    recorder.OnEpisodeStart(context);
    std::vector<double> p(VideoDomain().containers.size(), 0.0);
    for (size_t c = 0; c < p.size(); ++c) p[c] = 0.1 * static_cast<double>(c % 10);
    recorder.OnDecision(context, Decision::Act(Action::Look(0), p));
    for (auto _ : state) {
      scene.Move();
      recorder.OnPhysicsFrame(PhysicsFrame{scene.data()->time});  // one frame due per call
    }
    frames = recorder.writer().frames();
  }  // abandoned: the temporary file goes
  state.counters["frames"] = static_cast<double>(frames);
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) +
                 " views + belief panel + text + readPixels + yuv + h264");
}
BENCHMARK(BM_VideoFrameRecorded)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rummage::bench
