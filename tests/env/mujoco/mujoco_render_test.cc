// Headless rendering and perception in the style of MuJoCo's own tests: inline MJCF, checked against mj_ray.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/scene_mjcf.h"
#include "inference/unobserved_space.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

// A camera at the origin looking along +y at a box 1 m away; a second, smaller box hides right behind it.
constexpr char kOcclusionScene[] = R"(
<mujoco>
  <visual><global offwidth="640" offheight="480"/><map znear="0.01" zfar="50"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <camera name="eye" pos="0 0 0.5" xyaxes="1 0 0 0 0 1" fovy="45"/>
    <body name="front" pos="0 1 0.5">
      <freejoint/>
      <geom name="front" type="box" size="0.15 0.05 0.15" rgba="1 0 0 1"/>
    </body>
    <body name="rear" pos="0 1.4 0.5">
      <geom name="rear" type="box" size="0.05 0.05 0.05" rgba="0 1 0 1"/>
    </body>
  </worldbody>
</mujoco>)";

using MujocoRenderTest = testing::EglTest;

TEST_F(MujocoRenderTest, DepthMatchesMjRayAlongTheOpticalAxis) {
  const MjModelPtr model = LoadMjcfString(kOcclusionScene, "inline");
  const MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  for (const auto& [width, height] : {std::pair{320, 240}, std::pair{640, 480}}) {
    OffscreenRenderer renderer(model.get(), width, height);
    Frame frame;
    renderer.Render(data.get(), 0, &frame);
    // The optical axis is -Z of the camera frame; mj_ray from the camera along it.
    const mjtNum* r = data->cam_xmat;
    const mjtNum direction[3] = {-r[2], -r[5], -r[8]};
    int geom = -1;
    const double distance = mj_ray(model.get(), data.get(), data->cam_xpos, direction, nullptr, 1, -1, &geom);
    ASSERT_GT(distance, 0.0);
    // The axis passes between the four centre pixels: their mean depth is the depth on the axis.
    const int c = height / 2, m = width / 2;
    const double centre = 0.25 * (frame.depth[static_cast<size_t>((c - 1) * width + m - 1)] +
                                  frame.depth[static_cast<size_t>((c - 1) * width + m)] +
                                  frame.depth[static_cast<size_t>(c * width + m - 1)] +
                                  frame.depth[static_cast<size_t>(c * width + m)]);
    EXPECT_NEAR(centre, distance, 1e-3) << width << "x" << height;
    EXPECT_EQ(frame.segmentation[static_cast<size_t>(c * width + m)], geom);
    EXPECT_EQ(geom, mj_name2id(model.get(), mjOBJ_GEOM, "front"));
    EXPECT_EQ(frame.segmentation[0], -1);  // top-left corner: background
    EXPECT_GT(frame.depth[0], 0.99 * renderer.zfar());  // nothing there: the far plane
  }
}

TEST_F(MujocoRenderTest, AHiddenObjectIsNotDetectedAndTheSpaceBehindStaysUnknown) {
  const MjModelPtr model = LoadMjcfString(kOcclusionScene, "inline");
  const MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), 320, 240);
  Frame frame;
  renderer.Render(data.get(), 0, &frame);
  const int front = mj_name2id(model.get(), mjOBJ_GEOM, "front"), rear = mj_name2id(model.get(), mjOBJ_GEOM, "rear");
  auto detected = [&](int geom) {
    for (const GeomDetection& d : DetectGeoms(frame, 20)) {
      if (d.geom == geom) return true;
    }
    return false;
  };
  EXPECT_TRUE(detected(front));
  EXPECT_FALSE(detected(rear));

  // Depth into the octree of a "container" spanning x in [-0.4, 0.4], y in [0.8, 1.8], z in [0.2, 0.8].
  const Eigen::Vector3d origin(-0.4, 0.8, 0.2);
  UnobservedSpace space(ContainerGeometry{"box", {0.8, 1.0, 0.6}, 0.02});
  std::vector<Eigen::Vector3d> points = DepthToWorldPoints(frame, model.get(), data.get(), 0, 2);
  for (Eigen::Vector3d& p : points) p -= origin;
  space.InsertPointCloud(points, CameraPosition(data.get(), 0) - origin, 5.0);
  UnobservedSpace octomap_rule(space.geometry());
  octomap_rule.InsertPointCloud(points, CameraPosition(data.get(), 0) - origin, 5.0,
                                UnobservedSpace::SensorRule::kOctomap);
  // In front of the front box (world y 0.85): free. Behind it (world y 1.4, where the rear box is): unknown.
  const auto cell = [&](double x, double y, double z) {
    return space.CellAt(static_cast<int>((x - origin.x()) / 0.02), static_cast<int>((y - origin.y()) / 0.02),
                        static_cast<int>((z - origin.z()) / 0.02));
  };
  EXPECT_EQ(cell(0.01, 0.87, 0.51), CellState::kFree);
  // The front face: a surface; OctoMap's rule makes its cell occupied, the belief's leaves it unknown.
  EXPECT_EQ(cell(0.01, 0.951, 0.51), CellState::kUnknown);
  EXPECT_EQ(octomap_rule.CellAt(static_cast<int>((0.01 - origin.x()) / 0.02), static_cast<int>((0.951 - origin.y()) / 0.02),
                                static_cast<int>((0.51 - origin.z()) / 0.02)),
            CellState::kOccupied);
  EXPECT_EQ(cell(0.01, 1.41, 0.51), CellState::kUnknown);
  EXPECT_EQ(cell(0.31, 1.41, 0.51), CellState::kFree);  // beside the front box the view reaches further

  // Take the front box away (its free joint's position) and look again: now the rear one is seen.
  const int joint = model->body_jntadr[mj_name2id(model.get(), mjOBJ_BODY, "front")];
  data->qpos[model->jnt_qposadr[joint] + 0] = 2.0;
  mj_forward(model.get(), data.get());
  renderer.Render(data.get(), 0, &frame);
  EXPECT_TRUE(detected(rear));
}

TEST_F(MujocoRenderTest, EveryGeneratedDomainBecomesALoadableRenderableScene) {
  const Catalog catalog = Catalog::Load(testing::SourcePath("models/objects/catalog.json"));
  const KitchenDomainGenerator generator(catalog, KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2013, 3, static_cast<int>(*catalog.Find("cup")));
  const MjModelPtr model = LoadMjcfString(DomainToMjcf(domain, testing::KitchenObjects()), "domain 3");
  // The world, the cupboards, the side table and the objects.
  EXPECT_EQ(model->nbody, 2 + static_cast<int>(domain.containers.size() + domain.objects.size()));
  EXPECT_EQ(model->ncam, static_cast<int>(domain.containers.size()));
  const MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), 320, 240);
  Frame frame;
  for (int c = 0; c < model->ncam; ++c) {
    renderer.Render(data.get(), c, &frame);
    // Every object seen through cupboard c's camera stands in cupboard c, and it sees at least one.
    int seen = 0;
    for (const GeomDetection& d : DetectGeoms(frame, 30)) {
      const std::string name = mj_id2name(model.get(), mjOBJ_BODY, model->geom_bodyid[d.geom]);
      if (name.rfind("object_", 0) != 0) continue;
      ++seen;
      EXPECT_EQ(domain.objects[std::stoul(name.substr(7))].container, c) << name;
    }
    if (!domain.ObjectsIn(c).empty()) {
      EXPECT_GT(seen, 0) << "cupboard " << c;
    }
  }
}

TEST_F(MujocoRenderTest, BadInputGivesClearErrors) {
  testing::ExpectInputError([] { LoadMjcfString("<mujoco><worldbody><geom type='blob'/></worldbody></mujoco>", "bad.xml"); },
                            {"bad.xml", "mjcf", "MuJoCo cannot compile it"});
  const MjModelPtr model = LoadMjcfString(kOcclusionScene, "inline");
  testing::ExpectInputError([&] { OffscreenRenderer(model.get(), 1280, 960); },
                            {"visual.global", "smaller than the requested 1280x960"});
}

TEST(EglContextTest, UnknownPlatformIsAClearError) {
  ::setenv("RUMMAGE_EGL_PLATFORM", "teapot", 1);
  testing::ExpectInputError([] { EglContext::Create(); }, {"EGL", "RUMMAGE_EGL_PLATFORM", "teapot"});
  ::unsetenv("RUMMAGE_EGL_PLATFORM");
}

}  // namespace
}  // namespace rummage
