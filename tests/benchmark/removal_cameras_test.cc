// A video's cameras during a removal (benchmark/video/removal_cameras.h): while the PR2's arm takes an object out,
// the head view shows the hand and the object, and the overview beside the opening shows the arm reaching in; the
// views the looks had (the head camera as posed, the whole row) did not. Checked by what each camera really sees: a
// segmentation pass from the recorder's camera of every frame rendered during the removal. Also the geometry of the
// free cameras, and that looks keep their views.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "benchmark/video/episode_recorder.h"
#include "benchmark/video/removal_cameras.h"
#include "benchmark/video/video_scene.h"
#include "core/random.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/offscreen_renderer.h"
#include "planners/episode.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenObjects;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;
using RemovalCamerasTest = testing::EglTest;

// Where MuJoCo's free camera stands (lookat - distance * forward) and where it looks.
Eigen::Vector3d CameraPosition(const mjvCamera& c) {
  const double az = c.azimuth * M_PI / 180.0, el = c.elevation * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  return Eigen::Vector3d(c.lookat[0], c.lookat[1], c.lookat[2]) - c.distance * forward;
}

TEST(RemovalCameraGeometryTest, AFreeCameraStandsAtItsEyeAndAimsAtItsPoint) {
  const MjModelPtr model = LoadMjcfString("<mujoco/>", "empty");
  const mjModel* m = model.get();
  Rng rng(5);
  const auto point = [&] { return Eigen::Vector3d(4 * rng.Uniform() - 2, 4 * rng.Uniform() - 2, 2 * rng.Uniform()); };
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d eye = point(), at = point();
    if ((at - eye).norm() < 0.01) continue;
    const mjvCamera camera = FreeCameraFrom(m, eye, at);
    EXPECT_LT((CameraPosition(camera) - eye).norm(), 1e-9);
    EXPECT_LT((Eigen::Vector3d(camera.lookat[0], camera.lookat[1], camera.lookat[2]) - at).norm(), 1e-12);
  }
}

TEST(RemovalCameraGeometryTest, TheHeadAimsAtTheObjectThenBetweenItAndTheHandWithoutJumping) {
  RemovalFocus focus;
  focus.object = Eigen::Vector3d(1.0, 0.5, 1.1);
  EXPECT_EQ(HeadAim(focus), focus.object);  // no hand moves (a scripted slide)
  focus.hand = focus.object + Eigen::Vector3d(0.0, -1.0, 0.0);
  EXPECT_EQ(HeadAim(focus), focus.object);  // the hand far away
  focus.hand = focus.object + Eigen::Vector3d(0.0, -0.2, 0.0);
  EXPECT_LT((HeadAim(focus) - (focus.object + Eigen::Vector3d(0.0, -0.1, 0.0))).norm(), 1e-12);  // the midpoint
  focus.object_inside = false;  // carried out of the cupboard: still both
  EXPECT_LT((HeadAim(focus) - (focus.object + Eigen::Vector3d(0.0, -0.1, 0.0))).norm(), 1e-12);
  focus.hand = focus.object + Eigen::Vector3d(0.0, -1.0, 0.0);  // put down on the side table: the hand
  EXPECT_EQ(HeadAim(focus), *focus.hand);
  focus.object_inside = true;
  Eigen::Vector3d last = focus.object;
  for (double d = 1.0; d >= 0.0; d -= 0.001) {
    focus.hand = focus.object + Eigen::Vector3d(0.0, -d, 0.0);
    const Eigen::Vector3d aim = HeadAim(focus);
    EXPECT_LT((aim - last).norm(), 0.003) << "at " << d << " m";
    last = aim;
  }
}

// One cupboard at counter height: a cup hidden behind a detergent bottle, which the arm takes out.
Domain DetergentBeforeCup() {
  Domain d;
  d.containers.push_back(ContainerGeometry{"counter", {0.40, 0.34, 0.30}, 0.02});
  d.objects.push_back({Type("detergent"), 0, Box3{{0.15, 0.03, 0.0}, {0.25, 0.10, 0.24}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.16, 0.22, 0.0}, {0.24, 0.30, 0.10}}});
  d.target_type = Type("cup");
  return d;
}

class RemoveFirstPolicy final : public Policy {
 public:
  Decision Choose(SearchContext& context) override {
    const std::vector<int> removable = context.RemovableObjects(0);
    if (removable.empty()) return Decision::GiveUp("nothing to remove", {1.0});
    return Decision::Act(Action::Remove(removable.front()), {1.0});
  }
};

// While a removal runs: which object, from its decision to its step.
class RemovalWatch final : public EpisodeObserver {
 public:
  void OnDecision(const SearchContext&, const Decision& d) override {
    object = d.status == Decision::Status::kAct && d.action.kind == Action::Kind::kRemove ? d.action.object : -1;
  }
  void OnStep(const Action&, const StepResult&) override { object = -1; }
  int object = -1;
};

// Pixels of each thing of interest in one camera's view.
struct Seen {
  int object = 0, hand = 0, arm = 0, cupboard = 0;
};

// In how many frames each was seen (more than 20 pixels of it), and the arm's pixels in all.
struct CameraTally {
  int frames = 0, object = 0, hand = 0, arm = 0, hand_and_object = 0, cupboard = 0;
  long arm_pixels = 0;
  void Add(const Seen& s) {
    ++frames;
    object += s.object > 20;
    hand += s.hand > 20;
    arm += s.arm > 20;
    cupboard += s.cupboard > 20;
    hand_and_object += s.object > 20 && s.hand > 20;
    arm_pixels += s.arm;
  }
};

bool StartsWith(const char* name, const std::string& prefix) {
  return name != nullptr && std::strncmp(name, prefix.c_str(), prefix.size()) == 0;
}

TEST_F(RemovalCamerasTest, DuringAnArmRemovalTheHeadSeesTheHandAndTheObjectAndTheOverviewTheArm) {
  const Domain domain = DetergentBeforeCup();
  MujocoWorldOptions options = testing::Pr2WorldOptions();
  options.floor_height = 1.0;
  options.removal = RemovalStrategy::kPr2Arm;
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  world.Reset(3);
  MujocoWorldScene scene(world);
  RecorderOptions recorder_options;
  recorder_options.video.width = 320;
  recorder_options.video.height = 240;
  recorder_options.video.fps = 10;
  recorder_options.keep_strip = true;
  recorder_options.strip_grasps = true;
  const std::string path = testing::WriteTempFile("arm-removal.mp4", "");
  EpisodeRecorder recorder(scene, KitchenCatalog(), recorder_options, path);
  const mjModel* m = world.model();
  OffscreenRenderer eyes(m, 160, 120, OffscreenRenderer::Buffers::kPerception);
  RemovalWatch watch;
  CameraTally head, overview, look_head, look_overview;
  Frame frame;
  const auto seen = [&](const mjvCamera& camera, int object, const std::string& hand_prefix) {
    eyes.RenderPerception(world.data(), camera, &frame);
    Seen s;
    for (int32_t g : frame.segmentation) {
      if (g < 0) continue;
      const int body = m->geom_bodyid[g];
      const char* name = mj_id2name(m, mjOBJ_BODY, body);
      if (body == world.ObjectBody(object)) ++s.object;
      if (StartsWith(name, hand_prefix)) ++s.hand;
      if (StartsWith(name, hand_prefix.substr(0, 2))) ++s.arm;  // "r_" or "l_": the whole arm, the hand included
      if (StartsWith(name, "cupboard_0")) ++s.cupboard;
    }
    return s;
  };
  mjvCamera row_overview{};
  recorder.set_frame_hook([&](const std::vector<uint8_t>&) {
    if (watch.object < 0) {
      row_overview = recorder.overview_camera();  // the look's
      return;
    }
    const int hand = world.MovingHandBody();
    if (hand < 0) return;
    // The hand: every body of the gripper ("r_gripper_..."), the tool frame's own name less "_tool_frame".
    std::string prefix = mj_id2name(m, mjOBJ_BODY, hand);
    prefix = prefix.substr(0, prefix.find("_tool_frame"));
    head.Add(seen(recorder.head_camera(), watch.object, prefix));
    overview.Add(seen(recorder.overview_camera(), watch.object, prefix));
    // What the views the looks had would have shown at the same moment.
    look_head.Add(seen(FixedCamera(world.HeadCamera()), watch.object, prefix));
    look_overview.Add(seen(row_overview, watch.object, prefix));
  });
  RemoveFirstPolicy policy;
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(3);
  ObserverList observers({&watch, &recorder});
  const EpisodeResult result =
      RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{}, &observers);
  ASSERT_EQ(result.status, EpisodeStatus::kFound);
  ASSERT_EQ(result.removals.size(), 1u) << "the arm took the detergent out";
  ASSERT_GE(head.frames, 40) << "the removal's physics frames";
  EXPECT_EQ(recorder.kept_frames(), 2u) << "the removal's nearest frame, and the end's";
  std::cerr << "frames " << head.frames << "; head view: object " << head.object << ", hand " << head.hand
            << ", both " << head.hand_and_object << "; the look's head camera: object " << look_head.object
            << ", hand " << look_head.hand << ", both " << look_head.hand_and_object << "\noverview: arm "
            << overview.arm << " (" << overview.arm_pixels << " px), cupboard " << overview.cupboard << ", object "
            << overview.object << "; the row's overview: arm " << look_overview.arm << " (" << look_overview.arm_pixels
            << " px), cupboard " << look_overview.cupboard << "\n";
  // The head view: the object until it is put down, the hand once it comes near, both while it takes hold; the
  // look's head camera never sees the hand.
  EXPECT_GE(head.object, 0.6 * head.frames);
  EXPECT_GE(head.hand, 0.6 * head.frames);
  EXPECT_GE(head.hand_and_object, 0.35 * head.frames);
  EXPECT_GT(head.hand, look_head.hand + 0.5 * head.frames);
  // The overview: the cupboard and the arm reaching into it in every frame, the object through the opening until it
  // is put down. The row's overview looked at the robot's back, which hid the cupboard.
  EXPECT_GE(overview.arm, 0.95 * overview.frames);
  EXPECT_GE(overview.cupboard, 0.95 * overview.frames);
  EXPECT_GE(overview.object, 0.6 * overview.frames);
  EXPECT_LT(look_overview.cupboard, 0.1 * overview.frames);
}

}  // namespace
}  // namespace rummage
