// The MuJoCo world: scenes from domains settle, perception sees what rendering shows, removals physically take
// objects out, and two instances with the same seed stay bitwise identical.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "env/kitchen_domains.h"
#include "benchmark/runner/suite_runner.h"
#include "benchmark/runner/trial.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/egl_device.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/perception.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/urdf_to_mjcf.h"
#include "inference/unobserved_space.h"
#include "env/search_task.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "planners/policy_registry.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::SeenIds;

using testing::KitchenCatalog;
using testing::KitchenObjects;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;

// A cup right behind a wide bowl stack, a can beside it.
Domain HiddenCupDomain() {
  Domain d;
  d.containers.push_back(ContainerGeometry{"c", {0.40, 0.34, 0.30}, 0.02});
  d.objects.push_back({Type("plate_stack"), 0, Box3{{0.0, 0.0, 0.0}, {0.24, 0.24, 0.10}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.08, 0.25, 0.0}, {0.16, 0.33, 0.10}}});
  d.objects.push_back({Type("can"), 0, Box3{{0.30, 0.02, 0.0}, {0.37, 0.09, 0.11}}});
  d.target_type = Type("cup");
  return d;
}

using MujocoWorldTest = testing::EglTest;

// The shipped PR2 looking through its head camera, with containers stacked `shelves` high.
MujocoWorldOptions Pr2Options(int shelves) {
  MujocoWorldOptions options;
  options.shelves_per_unit = shelves;
  options.robot_urdf = testing::SourcePath("models/robots/pr2/pr2.urdf");
  options.robot_extras = testing::SourcePath("models/robots/pr2/pr2_mjcf.json");
  return options;
}

TEST_F(MujocoWorldTest, ObjectsOnShelvesSettleStably) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2013, 5, Type("pot"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  const std::vector<double> start(world.data()->xpos, world.data()->xpos + 3 * world.model()->nbody);
  world.Simulate(static_cast<int>(2.0 / world.model()->opt.timestep));
  for (int b = 1; b < world.model()->nbody; ++b) {
    double moved = 0.0;
    for (int k = 0; k < 3; ++k) moved += std::pow(world.data()->xpos[3 * b + k] - start[static_cast<size_t>(3 * b + k)], 2);
    EXPECT_LT(std::sqrt(moved), 1e-3) << mj_id2name(world.model(), mjOBJ_BODY, b);
  }
}

// Shelf units: containers stacked three high, each centred over the one below; objects on every shelf settle, and
// the PR2 sees into every shelf that holds something.
TEST_F(MujocoWorldTest, ShelfUnitsStackContainersAndTheRobotSeesIntoEachShelf) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2013, 5, Type("cup"));
  const SceneLayout layout = LayoutScene(domain, {SceneArrangement::kRow, 3});
  for (size_t c = 0; c < domain.containers.size(); ++c) {
    const Eigen::Vector3d& o = layout.frames[c].origin;
    if (c % 3 == 0) {
      EXPECT_EQ(o.z(), kShelfUnitFloorHeight);
      EXPECT_EQ(layout.base_heights[c], 0.0);
      continue;
    }
    const Eigen::Vector3d& below = layout.frames[c - 1].origin;
    EXPECT_NEAR(o.z(), below.z() + domain.containers[c - 1].interior[2] + 2 * kWallThickness, 1e-12);
    EXPECT_NEAR(o.x() + domain.containers[c].interior[0] / 2, below.x() + domain.containers[c - 1].interior[0] / 2, 1e-12);
  }
  const MujocoWorldOptions options = Pr2Options(3);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  const std::vector<double> start(world.data()->xpos, world.data()->xpos + 3 * world.model()->nbody);
  world.Simulate(static_cast<int>(2.0 / world.model()->opt.timestep));
  for (size_t i = 0; i < domain.objects.size(); ++i) {
    const int b = mj_name2id(world.model(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
    double moved = 0.0;
    for (int k = 0; k < 3; ++k) moved += std::pow(world.data()->xpos[3 * b + k] - start[static_cast<size_t>(3 * b + k)], 2);
    EXPECT_LT(std::sqrt(moved), 1e-3) << "object " << i;
  }
  world.Reset(0);
  for (int c = 0; c < world.num_containers(); ++c) {
    const StepResult look = world.Step(Action::Look(c));
    if (!domain.ObjectsIn(c).empty()) {
      EXPECT_FALSE(look.observation.objects.empty()) << "shelf " << c;
    }
    for (const ObjectSighting& s : look.observation.objects) EXPECT_EQ(s.container, c);
  }
}

// A shelf above the camera: the PR2 raises its torso to look into it level; for a low one it keeps it down.
TEST_F(MujocoWorldTest, ThePr2RaisesItsTorsoForHighShelves) {
  Domain domain;
  for (int c = 0; c < 3; ++c) {
    domain.containers.push_back(ContainerGeometry{"tall" + std::to_string(c), {0.40, 0.34, 0.40}, 0.02});
    domain.objects.push_back({Type("cup"), c, Box3{{0.1, 0.1, 0.0}, {0.18, 0.18, 0.10}}});
  }
  domain.target_type = Type("cup");
  const MujocoWorldOptions options = Pr2Options(3);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  const int torso = mj_name2id(world.model(), mjOBJ_JOINT, "torso_lift_joint");
  ASSERT_GE(torso, 0);
  const double* qpos = world.data()->qpos + world.model()->jnt_qposadr[torso];
  const StepResult low = world.Step(Action::Look(0));
  EXPECT_EQ(*qpos, 0.0);
  EXPECT_EQ(low.observation.objects.size(), 1u);
  const StepResult high = world.Step(Action::Look(2));
  EXPECT_GT(*qpos, 0.05);
  EXPECT_EQ(high.observation.objects.size(), 1u);
  EXPECT_EQ(world.data()->qpos[world.model()->jnt_qposadr[mj_name2id(world.model(), mjOBJ_JOINT, "base_y")]],
            -options.stand_off);  // tall shelves: no need to step back
  // Level with the top shelf's interior centre, up to the torso's range and the head tilt's small effect.
  const double centre = world.ContainerOrigin(2).z() + 0.20;
  EXPECT_NEAR(high.observation.clouds.at(0).origin.z() + world.ContainerOrigin(2).z(), centre, 0.05);
}

// A low, short shelf seen from above: the board over its opening would hide its back, so the PR2 steps back until
// it sees the cup standing against the back wall.
TEST_F(MujocoWorldTest, ThePr2StepsBackToSeeTheBackOfALowShelf) {
  Domain domain;
  for (int c = 0; c < 2; ++c) {
    domain.containers.push_back(ContainerGeometry{"short" + std::to_string(c), {0.40, 0.34, 0.14}, 0.02});
  }
  domain.objects.push_back({Type("cup"), 0, Box3{{0.16, 0.26, 0.0}, {0.24, 0.34, 0.10}}});
  domain.target_type = Type("cup");
  const MujocoWorldOptions options = Pr2Options(2);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  const StepResult look = world.Step(Action::Look(0));
  EXPECT_LT(world.data()->qpos[world.model()->jnt_qposadr[mj_name2id(world.model(), mjOBJ_JOINT, "base_y")]],
            -options.stand_off - 0.1);
  EXPECT_EQ(look.observation.objects.size(), 1u) << "the cup at the back of the low shelf is not in view";
  EXPECT_TRUE(SearchTask(domain.target_type).Reports(look.observation));
}

TEST_F(MujocoWorldTest, RemovingTheFrontObjectRevealsTheHiddenOne) {
  const Domain domain = HiddenCupDomain();
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  const StepResult look = world.Step(Action::Look(0));
  ASSERT_TRUE(look.ok);
  EXPECT_EQ(SeenIds(look.observation), (std::vector<int>{0, 2}));
  ASSERT_EQ(look.observation.clouds.size(), 1u);
  EXPECT_GT(look.observation.clouds[0].points.size(), 1000u);
  EXPECT_EQ(world.Step(Action::Remove(1)).info.refusal, Refusal::kNotSeen);
  const StepResult removal = world.Step(Action::Remove(0));
  ASSERT_TRUE(removal.ok) << removal.info.refusal_text;
  EXPECT_EQ(SeenIds(removal.observation), (std::vector<int>{1}));
  const SearchTask task(domain.target_type, &domain);
  EXPECT_TRUE(task.Reports(removal.observation));  // the target, the cup, is in view now
  EXPECT_FALSE(task.Reports(look.observation));
  // The plate stack physically left the cupboard and stands on the side table, and sliding it out barely moved
  // its neighbours.
  const int body = mj_name2id(world.model(), mjOBJ_BODY, "object_0");
  const Eigen::Vector3d slot = SideTableSlot(0);
  EXPECT_NEAR(world.data()->xpos[3 * body + 0], slot.x(), 0.01);
  EXPECT_NEAR(world.data()->xpos[3 * body + 1], slot.y(), 0.01);
  EXPECT_NEAR(world.data()->xpos[3 * body + 2], kTableHeight + 0.05, 0.005);
  EXPECT_LT(removal.info.disturbance_m, 0.002);
  EXPECT_GT(removal.info.sim_time, look.info.sim_time + 0.5);
  EXPECT_EQ(removal.info.visible_objects, 2);  // the cup and the can
  EXPECT_TRUE(removal.info.physics_warnings.empty());
  const StepResult twice = world.Step(Action::Remove(0));
  EXPECT_FALSE(twice.ok);
  EXPECT_EQ(twice.info.refusal, Refusal::kAlreadyRemoved);
}

// During a removal the objects it cannot reach are held still with their contacts off: afterwards those of other
// cupboards and those on the side table are exactly where they were (bit for bit), their contacts are back, and
// the removed container's neighbours did simulate (they rest on its floor through real contacts).
TEST_F(MujocoWorldTest, ARemovalHoldsStillWhatItCannotReach) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(3, 4, Type("cup"));
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  const mjModel* m = world.model();
  const std::vector<int> contype(m->geom_contype, m->geom_contype + m->ngeom);
  const auto pose = [&](size_t o) {
    const int adr = m->jnt_qposadr[m->body_jntadr[mj_name2id(m, mjOBJ_BODY, ("object_" + std::to_string(o)).c_str())]];
    return std::vector<double>(world.data()->qpos + adr, world.data()->qpos + adr + 7);
  };
  int removals = 0;
  for (int c = 0; c < 3; ++c) {
    ASSERT_TRUE(world.Step(Action::Look(c)).ok);
    const std::vector<int> removable = world.RemovableObjects(c);
    if (removable.empty()) continue;
    std::vector<std::vector<double>> before;
    for (size_t o = 0; o < domain.objects.size(); ++o) before.push_back(pose(o));
    const StepResult removal = world.Step(Action::Remove(removable[0]));
    ASSERT_TRUE(removal.ok) << removal.info.refusal_text;
    ++removals;
    bool own_moved = false;
    for (size_t o = 0; o < domain.objects.size(); ++o) {
      if (static_cast<int>(o) == removable[0]) continue;
      if (domain.objects[o].container != c || world.IsRemoved(static_cast<int>(o))) {
        EXPECT_EQ(pose(o), before[o]) << "object " << o << " during a removal from container " << c;
      } else {
        own_moved = own_moved || pose(o) != before[o];
      }
    }
    EXPECT_TRUE(own_moved || world.RemovableObjects(c).empty()) << "container " << c << "'s objects never simulated";
    EXPECT_EQ(std::vector<int>(m->geom_contype, m->geom_contype + m->ngeom), contype);
    EXPECT_LT(removal.info.disturbance_m, 0.002);
  }
  EXPECT_GE(removals, 2);
}

// The one-pass perception (segmentation pass with its depth, other cupboards' objects and the side table left out,
// rays clipped to the container) against the old way: a colour pass and a segmentation pass of the whole scene and
// OctoMap's insertPointCloud over whole rays. On generated domains, with the PR2 at cupboards and shelf units, before
// and after removals (objects on the side table), after every look: the same objects in view, and every interior
// cell in the same state, when the old colour pass is not multisampled. With MuJoCo's default 4x multisampling the
// old pass's depth differs at silhouettes (the resolve keeps one sample, not the pixel centre that the
// back-projection assumes): those cells are counted and printed, not required equal.
TEST_F(MujocoWorldTest, OnePassPerceptionSeesWhatTheTwoPassPerceptionSaw) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  int looks = 0;
  size_t known_cells = 0, known_differ_msaa = 0, state_differ_msaa = 0;
  for (const int shelves : {1, 2}) {
    for (const uint64_t index : {static_cast<uint64_t>(shelves)}) {  // a domain each, cupboards and shelf units
      const Domain domain = generator.Generate(7, index, Type("cup"));
      MujocoWorldOptions options = Pr2Options(shelves);
      MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
      OffscreenRenderer exact(world.model(), options.width, options.height, OffscreenRenderer::Buffers::kPerception);
      OffscreenRenderer multisampled(world.model(), options.width, options.height);
      struct Spaces {
        std::vector<UnobservedSpace> exact, multisampled, now;
      } spaces;
      for (const ContainerGeometry& c : domain.containers) {
        spaces.exact.emplace_back(c);
        spaces.multisampled.emplace_back(c);
        spaces.now.emplace_back(c);
      }
      const auto check_look = [&](int c, const StepResult& step) {
        ASSERT_TRUE(step.ok) << step.info.refusal_text;
        ASSERT_EQ(step.observation.clouds.size(), 1u);
        const std::string where = "shelves " + std::to_string(shelves) + " domain " + std::to_string(index) +
                                  " container " + std::to_string(c);
        const int camera = world.ViewCamera(c);
        const PointCloudSighting& cloud = step.observation.clouds.front();
        const Eigen::Vector3d& container_origin = world.ContainerOrigin(c);
        const std::vector<int> in_view_now = world.ObjectsInView(c);  // the same pose: the look just posed it
        spaces.now[static_cast<size_t>(c)].InsertPointCloud(cloud.points, cloud.origin, cloud.max_range,
                                                            UnobservedSpace::SensorRule::kOctomap);
        const OccupancyGrid now = spaces.now[static_cast<size_t>(c)].ToGrid();
        // The old observation through one renderer into its spaces; returns its grid.
        const auto old_look = [&](OffscreenRenderer& renderer, std::vector<UnobservedSpace>& old_spaces) {
          Frame frame;
          renderer.Render(world.data(), camera, &frame);
          std::vector<int> pixels(domain.objects.size(), 0);
          for (const GeomDetection& d : DetectGeoms(frame, 1)) {
            const std::string body = mj_id2name(world.model(), mjOBJ_BODY, world.model()->geom_bodyid[d.geom]);
            if (body.rfind("object_", 0) == 0) pixels[std::stoul(body.substr(7))] += d.pixels;
          }
          std::vector<int> in_view;  // of cupboard c, not removed, with enough pixels in the whole scene's render
          for (size_t o = 0; o < pixels.size(); ++o) {
            if (pixels[o] >= options.min_pixels && domain.objects[o].container == c &&
                !world.IsRemoved(static_cast<int>(o))) {
              in_view.push_back(static_cast<int>(o));
            }
          }
          EXPECT_EQ(in_view_now, in_view) << where;
          std::vector<Eigen::Vector3d> points =
              DepthToWorldPoints(frame, world.model(), world.data(), camera, options.cloud_stride);
          for (Eigen::Vector3d& p : points) p -= container_origin;
          old_spaces[static_cast<size_t>(c)].InsertPointCloudUnclipped(points, cloud.origin, cloud.max_range);
          return old_spaces[static_cast<size_t>(c)].ToGrid();
        };
        const OccupancyGrid before = old_look(exact, spaces.exact);
        const OccupancyGrid before_msaa = old_look(multisampled, spaces.multisampled);
        const auto cells = before.cells();
        for (int k = 0; k < cells[2]; ++k) {
          for (int j = 0; j < cells[1]; ++j) {
            for (int i = 0; i < cells[0]; ++i) {
              ASSERT_EQ(now.at(i, j, k), before.at(i, j, k)) << where << " cell " << i << "," << j << "," << k;
              known_cells += before.at(i, j, k) != CellState::kUnknown;
              known_differ_msaa += (before_msaa.at(i, j, k) == CellState::kUnknown) != (now.at(i, j, k) == CellState::kUnknown);
              state_differ_msaa += before_msaa.at(i, j, k) != now.at(i, j, k);
            }
          }
        }
        ++looks;
      };
      for (int c = 0; c < world.num_containers(); ++c) check_look(c, world.Step(Action::Look(c)));
      // Two removals (objects now on the side table), then every container again.
      for (int removals = 0; removals < 2; ++removals) {
        for (int c = 0; c < world.num_containers(); ++c) {
          const std::vector<int> removable = world.RemovableObjects(c);
          if (removable.empty()) continue;
          check_look(c, world.Step(Action::Remove(removable.front())));
          break;
        }
      }
      for (int c = 0; c < world.num_containers(); ++c) check_look(c, world.Step(Action::Look(c)));
    }
  }
  EXPECT_GT(looks, 40);
  EXPECT_GT(known_cells, 100000u) << "the looks must see into the containers for the comparison to mean much";
  std::cout << "one-pass perception: " << looks << " looks, " << known_cells << " known cells, all the same as the "
            << "two-pass without multisampling; against the default 4x multisampled colour pass " << known_differ_msaa
            << " cells differ in known/unknown and " << state_differ_msaa << " in state\n";
}

TEST_F(MujocoWorldTest, ThePr2sHeadCameraLooksIntoTheCupboard) {
  // Seen from the PR2's head (about 1.5 m up, looking down), a cup behind a plate stack of its own height would be
  // visible over it; behind a tall cereal box it is not.
  Domain domain = HiddenCupDomain();
  domain.objects[0] = {Type("cereal_box"), 0, Box3{{0.0, 0.0, 0.0}, {0.19, 0.07, 0.27}}};
  const MujocoWorldOptions options = Pr2Options(1);
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  const StepResult look = world.Step(Action::Look(0));
  ASSERT_TRUE(look.ok);
  EXPECT_EQ(SeenIds(look.observation), (std::vector<int>{0, 2}));
  // The robot stands in front of the opening and its camera is above the interior floor, outside the cupboard.
  const Eigen::Vector3d camera = look.observation.clouds.at(0).origin;
  EXPECT_LT(camera.y(), 0.0);
  EXPECT_GT(camera.z(), 0.0);
  const StepResult removal = world.Step(Action::Remove(0));
  ASSERT_TRUE(removal.ok) << removal.info.refusal_text;
  EXPECT_EQ(SeenIds(removal.observation), (std::vector<int>{1}));
}

TEST_F(MujocoWorldTest, SameSeedSameStateBitForBit) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2013, 7, Type("cup"));
  MujocoWorld a(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{}), b(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  a.Reset(11);
  b.Reset(11);
  for (MujocoWorld* w : {&a, &b}) {
    for (int c = 0; c < w->num_containers(); ++c) w->Step(Action::Look(c));
    for (int step = 0; step < 3; ++step) {
      for (int c = 0; c < w->num_containers(); ++c) {
        const std::vector<int> removable = w->RemovableObjects(c);
        if (!removable.empty()) {
          ASSERT_TRUE(w->Step(Action::Remove(removable.front())).ok);
          break;
        }
      }
    }
    w->Simulate(200);
  }
  ASSERT_EQ(a.model()->nq, b.model()->nq);
  EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * static_cast<size_t>(a.model()->nq)), 0);
  EXPECT_EQ(std::memcmp(a.data()->qvel, b.data()->qvel, sizeof(mjtNum) * static_cast<size_t>(a.model()->nv)), 0);
}

// The noisy detector: misses at its rate, seeded by Reset, and confusions that report another type and keep it.
TEST_F(MujocoWorldTest, NoisyDetectorMissesAndConfusesAsSeeded) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const Domain domain = generator.Generate(2013, 7, Type("cup"));
  MujocoWorldOptions options;
  options.width = 160;
  options.height = 120;
  options.min_pixels = 8;
  options.miss_rate = 0.5;
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  const auto first_looks = [&](uint64_t seed, int* visible, int* missed) {
    world.Reset(seed);
    std::vector<int> ids;
    *visible = *missed = 0;
    for (int c = 0; c < world.num_containers(); ++c) {
      const StepResult r = world.Step(Action::Look(c));
      for (int id : SeenIds(r.observation)) ids.push_back(id);
      *visible += r.info.visible_objects;
      *missed += r.info.missed_detections;
    }
    return ids;
  };
  int visible = 0, missed = 0, total_visible = 0, total_missed = 0;
  const std::vector<int> a = first_looks(3, &visible, &missed);
  EXPECT_EQ(first_looks(3, &visible, &missed), a);  // same seed, same detections
  bool differs = false;
  for (uint64_t seed = 10; seed < 30; ++seed) {
    differs |= first_looks(seed, &visible, &missed) != a;
    total_visible += visible;
    total_missed += missed;
  }
  EXPECT_TRUE(differs);
  ASSERT_GT(total_visible, 200);
  // Binomial(n, 1/2): 5 standard deviations.
  EXPECT_NEAR(total_missed, total_visible / 2.0, 5 * std::sqrt(total_visible / 4.0));

  options.miss_rate = 0.0;
  options.confusion_rate = 1.0;
  MujocoWorld confused(domain, KitchenCatalog(), KitchenObjects(), options);
  confused.Reset(1);
  int reports = 0;
  for (int c = 0; c < confused.num_containers(); ++c) {
    for (const ObjectSighting& s : confused.Step(Action::Look(c)).observation.objects) {
      EXPECT_NE(s.type, domain.objects[static_cast<size_t>(s.object)].type);
      EXPECT_GE(s.type, 0);
      EXPECT_LT(s.type, static_cast<int>(KitchenCatalog().size()));
      ++reports;
    }
  }
  EXPECT_GT(reports, 10);
  MujocoWorldOptions bad = options;
  bad.miss_rate = 1.0;
  testing::ExpectInputError([&] { MujocoWorld(domain, KitchenCatalog(), KitchenObjects(), bad); }, {"miss_rate"});
}

TEST(MujocoSuiteTest, PoliciesRunClosedLoopInMujoco) {
  const std::string suite = testing::WriteTempFile("suite.json", R"({"name": "mujoco-test", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 3}, "mujoco": {"width": 160, "height": 120, "min_pixels": 8},
    "policies": [{"name": "sim-geom", "params": {"samples": 60}}, {"name": "oracle"}],
    "targets": [{"type": "cup"}], "trials": 2, "seed": 5})");
  const std::string dir = std::filesystem::path(suite).parent_path().string() + "/results";
  std::filesystem::remove_all(dir);
  const auto result = testing::RunRummage("bench run " + suite + " -o " + dir + " --no-progress --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["ran"].get<int>(), 4);
  // In the rendered world too, the target is never in view at the start: every search moves something.
  std::ifstream trials(dir + "/trials.jsonl");
  std::string line;
  while (std::getline(trials, line)) EXPECT_GT(nlohmann::json::parse(line)["items_moved"].get<int>(), 0) << line;
  const auto bad = testing::RunRummage("bench run " + testing::WriteTempFile("bad.json", R"({"name": "x", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(", "generator": {"name": "kitchen"},
    "mujoco": {"width": 4}, "policies": [{"name": "sim"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1})") +
                                       " -o " + dir + "-bad");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("mujoco.width"), std::string::npos) << bad.err;
}

// rummage render writes a PNG of what the robot sees (colour | depth | segmentation) and lists the detections.
TEST(MujocoCliTest, RenderWritesWhatTheRobotSees) {
  const std::string dir = std::filesystem::path(testing::WriteTempFile("x", "")).parent_path().string();
  const std::string catalog = testing::SourcePath("models/objects/catalog.json");
  const auto result = testing::RunRummage("render --catalog " + catalog +
                                          " --generate 3 --container 2 --width 160 --height 120 -o " + dir +
                                          "/view.png --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(result.out);
  EXPECT_GT(summary["detections"].size(), 0u);
  EXPECT_LE(summary["detections"].size(), summary["objects_in_container"].get<size_t>());
  std::ifstream png(dir + "/view.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // The IHDR chunk: 3 panels of 160 x 120.
  const auto be32 = [&](size_t at) {
    return (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at])) << 24) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 2])) << 8) | static_cast<uint8_t>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 480u);
  EXPECT_EQ(be32(20), 120u);
  const auto bad = testing::RunRummage("render --catalog " + catalog + " --generate 3 --container 99 -o " + dir +
                                       "/bad.png");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--container"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.png"));
}

// A (domain, target)'s world reset and reused for the next policy (the runner's TrialWorldCache) gives the records a
// world built anew for every trial gives; and context.json names what rendered.
TEST_F(MujocoWorldTest, AReusedWorldGivesTheRecordsOfANewOne) {
  const std::string path = testing::WriteTempFile("reuse.json", R"({"name": "mujoco-reuse", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 3},
    "mujoco": {"width": 160, "height": 120, "min_pixels": 8, "miss_rate": 0.2, "robot_urdf": ")" +
      testing::SourcePath("models/robots/pr2/pr2.urdf") + R"(", "robot_extras": ")" +
      testing::SourcePath("models/robots/pr2/pr2_mjcf.json") + R"("},
    "policies": [{"name": "systematic"}, {"name": "sim-geom", "params": {"samples": 60}}, {"name": "oracle"}],
    "targets": [{"type": "cup"}, {"type": "pot"}], "trials": 1, "seed": 9})");
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  WorldRegistry worlds;
  RegisterShelfWorld(worlds);
  RegisterMujocoWorld(worlds);
  const Suite suite = LoadSuite(path, policies, worlds);
  const SuiteSetup setup(suite, policies);
  TrialWorldCache cache;
  for (size_t trial = 0; trial < suite.num_trials(); ++trial) {
    const TrialKey key = TrialKey::FromIndex(suite, trial);
    nlohmann::json reused = RunTrial(setup, key, {}, &cache).ToJson(), fresh = RunTrial(setup, key).ToJson();
    reused.erase("timing");
    fresh.erase("timing");
    EXPECT_EQ(reused, fresh) << "trial " << trial;
  }
  const nlohmann::json rendering = RunContext(suite, 1)["world"]["rendering"];
  const RenderingInfo here = ThreadRenderingInfo();
  EXPECT_EQ(rendering["gl_renderer"], here.renderer);
  EXPECT_EQ(rendering["gl_vendor"], here.vendor);
  EXPECT_FALSE(here.renderer.empty());
  EXPECT_EQ(rendering["software"], IsSoftwareRenderer(here.renderer));
}

// The world compiles its scene with small physics memory and sizes its mjData afterwards: the model must be, byte
// for byte, the one compiled with the physics sizes written into the MJCF (what `rummage scene` writes).
TEST_F(MujocoWorldTest, CompilingWithSmallPhysicsMemoryChangesNothingButTheSizes) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  for (const int shelves : {1, 2}) {
    const Domain domain = generator.Generate(5, static_cast<uint64_t>(shelves), Type("cup"));
    MujocoWorldOptions options = Pr2Options(shelves);
    options.robot_mjcf = UrdfToMjcf(options.robot_urdf, options.robot_extras);
    const MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
    SceneOptions scene{options.width, options.height, options.robot_mjcf, options.Layout(), 0, {}};
    const MjModelPtr full = LoadMjcfString(DomainToMjcf(domain, KitchenObjects(), scene), "full");
    const mjModel* m = world.model();
    EXPECT_EQ(m->njmax, full->njmax);
    EXPECT_EQ(m->nconmax, full->nconmax);
    EXPECT_EQ(m->nstack, full->nstack);
    EXPECT_GT(m->njmax, static_cast<int>(CompileSizes(domain, scene).njmax));
    ASSERT_EQ(m->nbuffer, full->nbuffer);
    EXPECT_EQ(std::memcmp(m->buffer, full->buffer, static_cast<size_t>(m->nbuffer)), 0) << "shelves " << shelves;
    EXPECT_EQ(std::memcmp(&m->opt, &full->opt, sizeof(mjOption)), 0);
  }
}

// The hidden-target check looks through view-only worlds: they must see exactly what the world that then runs
// the trial sees (same objects in view, same segmentation and depth, pixel for pixel), and refuse to step.
TEST_F(MujocoWorldTest, AViewOnlyWorldSeesWhatASimulatingWorldSees) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  int looks = 0;
  for (const int shelves : {1, 3}) {
    const Domain domain = generator.Generate(11, static_cast<uint64_t>(shelves), Type("pot"));
    const MujocoWorldOptions options = Pr2Options(shelves);
    MujocoWorld simulating(domain, KitchenCatalog(), KitchenObjects(), options);
    MujocoWorld viewing(domain, KitchenCatalog(), KitchenObjects(), options, MujocoWorld::Use::kViewOnly);
    for (int c = 0; c < simulating.num_containers(); ++c, ++looks) {
      const std::string where = "shelves " + std::to_string(shelves) + " container " + std::to_string(c);
      EXPECT_EQ(viewing.ObjectsInView(c), simulating.ObjectsInView(c)) << where;
      EXPECT_EQ(viewing.last_frame().segmentation, simulating.last_frame().segmentation) << where;
      EXPECT_EQ(viewing.last_frame().depth, simulating.last_frame().depth) << where;
    }
    EXPECT_THROW(viewing.Step(Action::Look(0)), std::logic_error);
  }
  EXPECT_EQ(looks, 20);
}

// On this CPU-only machine rendering is llvmpipe: --require-gpu refuses before anything is written.
TEST(MujocoSuiteTest, RequireGpuRefusesSoftwareRendering) {
  const std::string suite = testing::WriteTempFile("gpu.json", R"({"name": "mujoco-gpu", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 3}, "mujoco": {"width": 160, "height": 120},
    "policies": [{"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 9})");
  const std::string dir = std::filesystem::path(suite).parent_path().string() + "/gpu-run";
  std::filesystem::remove_all(dir);
  const auto result = testing::RunRummage("bench run " + suite + " -o " + dir + " --no-progress --require-gpu");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("rummage: error: --require-gpu: rendering is in software (llvmpipe"), std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
  // A world that does not render has nothing to check.
  const std::string shelf = testing::WriteTempFile("gpu-shelf.json", R"({"name": "shelf-gpu", "world": "shelf",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 3}, "policies": [{"name": "systematic"}],
    "targets": [{"type": "cup"}], "trials": 1, "seed": 9})");
  const auto shelf_run = testing::RunRummage("bench run " + shelf + " -o " + dir + " --no-progress --require-gpu");
  EXPECT_EQ(shelf_run.exit_code, 0) << shelf_run.err;
  EXPECT_NE(shelf_run.err.find("does not render; --require-gpu has nothing to check"), std::string::npos);
}

// A MuJoCo suite gives the same records on one thread as on two (the redraw search is shared between the policies
// of a domain, whichever thread gets there first), with the noisy detector on.
TEST(MujocoSuiteTest, ResultsDoNotDependOnTheThreadCount) {
  const std::string suite = testing::WriteTempFile("threads.json", R"({"name": "mujoco-threads", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 3},
    "mujoco": {"width": 160, "height": 120, "min_pixels": 8, "miss_rate": 0.2},
    "policies": [{"name": "systematic"}, {"name": "sim-geom", "params": {"samples": 60}}, {"name": "oracle"}],
    "targets": [{"type": "cup"}], "trials": 2, "seed": 9})");
  const std::string base = std::filesystem::path(suite).parent_path().string();
  std::map<int, nlohmann::json> runs[2];
  for (int threads : {1, 2}) {
    const std::string dir = base + "/threads-" + std::to_string(threads);
    std::filesystem::remove_all(dir);
    const auto result = testing::RunRummage("bench run " + suite + " -o " + dir + " --no-progress --threads " +
                                            std::to_string(threads));
    ASSERT_EQ(result.exit_code, 0) << result.err;
    // What rendered is printed at the start and kept in context.json.
    EXPECT_NE(result.err.find("mujoco-threads: rendering on "), std::string::npos) << result.err;
    std::ifstream context_file(dir + "/context.json");
    const nlohmann::json context = nlohmann::json::parse(context_file);
    EXPECT_NE(result.err.find(context["world"]["rendering"]["gl_renderer"].get<std::string>()), std::string::npos);
    EXPECT_EQ(context["world"]["rendering"]["egl_platform"], "surfaceless");  // this machine has no GPU
    std::ifstream trials(dir + "/trials.jsonl");
    std::string line;
    while (std::getline(trials, line)) {
      nlohmann::json record = nlohmann::json::parse(line);
      record.erase("timing");
      runs[threads - 1][record["trial"].get<int>()] = record;
    }
  }
  ASSERT_EQ(runs[0].size(), 6u);
  EXPECT_EQ(runs[0], runs[1]);
  // The policies of a domain met the same domain (same redraw).
  for (int trial = 0; trial < 6; ++trial) {
    EXPECT_EQ(runs[0][trial]["domain_redraws"], runs[0][trial - trial % 3]["domain_redraws"]);
  }
}

// MuJoCo's warnings go into the step's info and the episode's record, never to a MUJOCO_LOG.TXT in the working
// folder: a contact buffer of one contact overflows as soon as two objects rest on the floor.
TEST_F(MujocoWorldTest, PhysicsWarningsAreCountedAndNoLogFileIsWritten) {
  const std::filesystem::path previous = std::filesystem::current_path();
  const std::filesystem::path folder = std::filesystem::path(testing::WriteTempFile("anchor-warn", "")).parent_path() / "cwd-warn";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::filesystem::current_path(folder);
  const Domain domain = HiddenCupDomain();
  MujocoWorldOptions options;
  options.max_contacts = 1;
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  world.Step(Action::Look(0));
  const StepResult removal = world.Step(Action::Remove(0));
  ASSERT_TRUE(removal.ok) << removal.info.refusal_text;
  ASSERT_TRUE(removal.info.physics_warnings.count("contact_full")) << "no contact_full warning";
  EXPECT_GT(removal.info.physics_warnings.at("contact_full"), 0);
  EXPECT_FALSE(removal.info.physics_unstable);
  // Through the episode loop the counts reach the episode's result (and so the trial record).
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  const auto policy = registry.Create("systematic", registry.ValidateParams("systematic", nullptr, "t", "p"));
  world.Reset(1);
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
  Rng rng(1);
  const EpisodeResult episode =
      RunEpisode(world, *policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{});
  EXPECT_EQ(episode.status, EpisodeStatus::kFound);
  EXPECT_GT(episode.physics_warnings.count("contact_full"), 0u);
  std::filesystem::current_path(previous);
  EXPECT_FALSE(std::filesystem::exists(folder / "MUJOCO_LOG.TXT")) << "MuJoCo wrote its log into the working folder";
}

// A simulation that diverges (a NaN velocity: MuJoCo resets the data) ends the episode with its own status.
TEST_F(MujocoWorldTest, ADivergedSimulationEndsTheEpisodeAsUnstable) {
  const Domain domain = HiddenCupDomain();
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  world.mutable_data()->qvel[world.model()->jnt_dofadr[world.model()->body_jntadr[mj_name2id(
      world.model(), mjOBJ_BODY, "object_2")]]] = std::nan("");
  PolicyRegistry registry;
  RegisterBuiltinPolicies(registry);
  const auto policy = registry.Create("systematic", registry.ValidateParams("systematic", nullptr, "t", "p"));
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy->posterior_options());
  Rng rng(1);
  const EpisodeResult episode =
      RunEpisode(world, *policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{});
  EXPECT_EQ(episode.status, EpisodeStatus::kPhysicsUnstable) << EpisodeStatusName(episode.status);
  EXPECT_GT(episode.physics_warnings.count("bad_qvel"), 0u);
}

// The volume cost model is honoured by the MuJoCo world as by the shelf world (the same formula), and sightings
// report where an object stands now.
TEST_F(MujocoWorldTest, VolumeCostsAndCurrentPoses) {
  const Domain domain = HiddenCupDomain();
  MujocoWorldOptions options;
  options.cost_model = CostModel::kVolume;
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), options);
  ShelfWorldOptions shelf_options;
  shelf_options.cost_model = CostModel::kVolume;
  ShelfWorld shelf(domain, shelf_options);
  // Costs are answered for what the searcher has seen; an unseen object costs what a missing one does.
  MujocoWorld costs(domain, KitchenCatalog(), KitchenObjects(), options);
  EXPECT_EQ(costs.ActionCost(Action::Remove(0)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(costs.ActionCost(Action::Remove(0)), costs.ActionCost(Action::Remove(99)));
  std::vector<int> seen;
  for (int c = 0; c < costs.num_containers(); ++c) {
    costs.Step(Action::Look(c));
    shelf.Step(Action::Look(c));
    for (int o = 0; o < 3; ++o) {
      if (costs.IsSeen(o) && shelf.IsSeen(o) && std::find(seen.begin(), seen.end(), o) == seen.end()) seen.push_back(o);
    }
  }
  ASSERT_GE(seen.size(), 2u);
  for (int o : seen) {
    EXPECT_DOUBLE_EQ(costs.ActionCost(Action::Remove(o)), shelf.ActionCost(Action::Remove(o)));
    EXPECT_GT(costs.ActionCost(Action::Remove(o)), 0.5);
  }
  EXPECT_NE(costs.ActionCost(Action::Remove(seen[0])), costs.ActionCost(Action::Remove(seen[1])));
  // Push the can 2 cm sideways before the first look: it is reported where it now stands.
  const int q = world.model()->jnt_qposadr[world.model()->body_jntadr[mj_name2id(world.model(), mjOBJ_BODY, "object_2")]];
  world.mutable_data()->qpos[q] += 0.02;
  mj_forward(world.model(), world.mutable_data());
  const StepResult look = world.Step(Action::Look(0));
  bool found_can = false;
  for (const ObjectSighting& s : look.observation.objects) {
    if (s.object != 2) continue;
    found_can = true;
    EXPECT_NEAR(s.box.min[0], domain.objects[2].box.min[0] + 0.02, 1e-9);
    EXPECT_NEAR(s.box.max[1], domain.objects[2].box.max[1], 1e-9);
  }
  EXPECT_TRUE(found_can);
  // Past the last id: refused as an unseen object is, in the same words (the hidden cup is object 1).
  EXPECT_EQ(world.Step(Action::Remove(5)).info.refusal, Refusal::kNotSeen);
  EXPECT_EQ(world.Step(Action::Remove(5)).info.refusal_text, "remove: object 5 has not been seen");
  EXPECT_EQ(world.Step(Action::Remove(1)).info.refusal_text, "remove: object 1 has not been seen");
}

// A detector that always confuses types never truly finds the target: trials that stop on a reported target are
// recorded as false detections, not as found.
TEST(MujocoSuiteTest, FalseDetectionsAreNotCountedAsFound) {
  const std::string suite = testing::WriteTempFile("confused.json", R"({"name": "mujoco-confused", "world": "mujoco",
    "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 2},
    "mujoco": {"width": 160, "height": 120, "min_pixels": 8, "confusion_rate": 1.0},
    "policies": [{"name": "systematic"}], "targets": [{"type": "glass"}], "trials": 2, "seed": 3, "max_removals": 30})");
  const std::string dir = std::filesystem::path(suite).parent_path().string() + "/results-confused";
  std::filesystem::remove_all(dir);
  const auto result = testing::RunRummage("bench run " + suite + " -o " + dir + " --no-progress");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::ifstream trials(dir + "/trials.jsonl");
  std::string line;
  int records = 0, false_detections = 0;
  while (std::getline(trials, line)) {
    const nlohmann::json record = nlohmann::json::parse(line);
    EXPECT_FALSE(record["found"].get<bool>()) << line;
    false_detections += record["status"].get<std::string>() == "false_detection";
    ++records;
  }
  EXPECT_EQ(records, 2);
  // With every type confused, some object is reported as a glass sooner or later: the search stops on it.
  EXPECT_GT(false_detections, 0);
}

}  // namespace
}  // namespace rummage
