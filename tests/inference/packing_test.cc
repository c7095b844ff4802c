#include "inference/packing.h"

#include <gtest/gtest.h>

#include <optional>

#include "core/random.h"
#include "inference/reference_packer.h"
#include "inference/unobserved_space.h"

namespace rummage {
namespace {

// Exhaustive search over every grid position and both orientations, scored by the documented rule.
std::optional<Placement> BruteForceBest(const OccupancyGrid& grid, const std::vector<bool>& taken,
                                        const std::array<int, 3>& tc, int type) {
  const auto [nx, ny, nz] = grid.cells();
  std::optional<Placement> best;
  for (int o = 0; o < (tc[0] == tc[1] ? 1 : 2); ++o) {
    const int fx = o == 0 ? tc[0] : tc[1], fy = o == 0 ? tc[1] : tc[0];
    for (int j0 = 0; j0 + fy <= ny; ++j0) {
      for (int i0 = 0; i0 + fx <= nx; ++i0) {
        bool ok = tc[2] <= nz;
        for (int j = j0; j < j0 + fy && ok; ++j) {
          for (int i = i0; i < i0 + fx && ok; ++i) {
            if (taken[static_cast<size_t>(j * nx + i)]) ok = false;
            for (int k = 0; k < tc[2] && ok; ++k) ok = grid.at(i, j, k) == CellState::kUnknown;
          }
        }
        if (!ok) continue;
        const Placement p{type, i0, j0, fx, fy, tc[2], o == 1};
        const auto rank = [](const Placement& q) { return std::make_tuple(-(q.j + q.fy), q.i, q.rotated ? 1 : 0); };
        if (!best || rank(p) < rank(*best)) best = p;
      }
    }
  }
  return best;
}

struct RandomScene {
  UnobservedSpace space;
  std::vector<std::array<double, 3>> sizes;
};

RandomScene MakeRandomScene(Rng& rng) {
  const double r = 0.01;
  ContainerGeometry geometry{"random",
                             {r * (10 + rng.Below(90)), r * (5 + rng.Below(40)), r * (5 + rng.Below(30))},
                             r};
  RandomScene scene{UnobservedSpace(geometry), {}};
  const int boxes = static_cast<int>(rng.Below(6));
  for (int b = 0; b < boxes; ++b) {
    Box3 box;
    for (int k = 0; k < 3; ++k) {
      const double a = rng.Uniform() * geometry.interior[k], c = rng.Uniform() * geometry.interior[k];
      box.min[k] = std::min(a, c);
      box.max[k] = std::max(a, c) + 0.005;
    }
    if (rng.Uniform() < 0.5) {
      scene.space.MarkFree(box);
    } else {
      scene.space.MarkOccupied(box);
    }
  }
  const int types = 1 + static_cast<int>(rng.Below(5));
  for (int t = 0; t < types; ++t) {
    scene.sizes.push_back({0.005 + 0.25 * rng.Uniform(), 0.005 + 0.2 * rng.Uniform(), 0.005 + 0.2 * rng.Uniform()});
  }
  return scene;
}

TEST(PackingPropertyTest, RandomScenesRespectEveryConstraintAndMatchBruteForce) {
  Rng rng(31);
  int placed_total = 0, refusals = 0;
  for (int scene_index = 0; scene_index < 150; ++scene_index) {
    RandomScene scene = MakeRandomScene(rng);
    const OccupancyGrid grid = scene.space.ToGrid();
    const PackingSpace space(grid, scene.sizes);
    const auto [nx, ny, nz] = grid.cells();
    Packer packer(space);
    ReferencePacker reference(scene.space, scene.sizes);
    std::vector<bool> taken(static_cast<size_t>(nx * ny), false);
    std::vector<Placement> placed;
    for (int attempt = 0; attempt < 40; ++attempt) {
      const int type = static_cast<int>(rng.Below(scene.sizes.size()));
      const std::optional<Placement> expected = BruteForceBest(grid, taken, space.template_cells(type), type);
      Placement got, reference_got;
      const bool ok = packer.TryPlace(type, &got);
      ASSERT_EQ(ok, expected.has_value()) << "scene " << scene_index << " attempt " << attempt;
      ASSERT_EQ(reference.TryPlace(type, &reference_got), ok);
      if (!ok) {
        ++refusals;
        continue;
      }
      ASSERT_EQ(std::make_tuple(got.i, got.j, got.fx, got.fy, got.rotated),
                std::make_tuple(expected->i, expected->j, expected->fx, expected->fy, expected->rotated));
      ASSERT_EQ(std::make_tuple(got.i, got.j, got.rotated),
                std::make_tuple(reference_got.i, reference_got.j, reference_got.rotated));
      // Inside the walls, on unknown cells only, not overlapping anything packed before.
      ASSERT_GE(got.i, 0);
      ASSERT_GE(got.j, 0);
      ASSERT_LE(got.i + got.fx, nx);
      ASSERT_LE(got.j + got.fy, ny);
      ASSERT_LE(got.fz, nz);
      const Box3 box = got.ToBox(grid.resolution());
      for (const Placement& other : placed) ASSERT_FALSE(box.Overlaps(other.ToBox(grid.resolution())));
      for (int j = got.j; j < got.j + got.fy; ++j) {
        for (int i = got.i; i < got.i + got.fx; ++i) {
          for (int k = 0; k < got.fz; ++k) ASSERT_EQ(grid.at(i, j, k), CellState::kUnknown);
          taken[static_cast<size_t>(j * nx + i)] = true;
        }
      }
      placed.push_back(got);
      ++placed_total;
    }
  }
  // The random scenes must exercise both outcomes, or the test proves nothing.
  EXPECT_GT(placed_total, 500);
  EXPECT_GT(refusals, 500);
}

TEST(PackingTest, FillsBackToFrontThenLeftToRight) {
  const ContainerGeometry geometry{"shelf", {0.30, 0.20, 0.20}, 0.01};
  const UnobservedSpace unobserved(geometry);
  const PackingSpace space(unobserved.ToGrid(), {{0.10, 0.10, 0.10}});
  Packer packer(space);
  std::vector<std::pair<int, int>> corners;
  Placement p;
  while (packer.TryPlace(0, &p)) corners.emplace_back(p.i, p.j);
  const std::vector<std::pair<int, int>> expected = {{0, 10}, {10, 10}, {20, 10}, {0, 0}, {10, 0}, {20, 0}};
  EXPECT_EQ(corners, expected);
}

TEST(PackingTest, TurnsAnObjectWhenOnlyTheTurnedOrientationFits) {
  const ContainerGeometry geometry{"narrow", {0.10, 0.30, 0.20}, 0.01};
  const UnobservedSpace unobserved(geometry);
  const PackingSpace space(unobserved.ToGrid(), {{0.25, 0.05, 0.10}});
  Packer packer(space);
  Placement p;
  ASSERT_TRUE(packer.TryPlace(0, &p));
  EXPECT_TRUE(p.rotated);
  EXPECT_EQ(p.fx, 5);
  EXPECT_EQ(p.fy, 25);
  EXPECT_EQ(p.j + p.fy, 30);  // pushed to the back wall
}

TEST(PackingTest, NeverUsesSpaceBelowAKnownOverhangOrAboveTheCeiling) {
  const ContainerGeometry geometry{"shelf", {0.20, 0.20, 0.10}, 0.01};
  UnobservedSpace unobserved(geometry);
  unobserved.MarkOccupied(Box3{{0.0, 0.0, 0.06}, {0.20, 0.20, 0.07}});  // a known plank 6 cm above the floor
  const PackingSpace space(unobserved.ToGrid(), {{0.05, 0.05, 0.05}, {0.05, 0.05, 0.08}, {0.05, 0.05, 0.12}});
  EXPECT_TRUE(space.fits_empty(0));
  EXPECT_FALSE(space.fits_empty(1));
  EXPECT_FALSE(space.fits_empty(2));
  EXPECT_EQ(space.clearance(3, 3), 6);
}

TEST(PackingTest, WidestSupportedContainerUsesAllWords) {
  const ContainerGeometry geometry{"wide", {5.12, 0.05, 0.05}, 0.01};
  const UnobservedSpace unobserved(geometry);
  const PackingSpace space(unobserved.ToGrid(), {{0.70, 0.05, 0.05}});
  Packer packer(space);
  Placement p;
  int count = 0;
  while (packer.TryPlace(0, &p)) {
    EXPECT_EQ(p.i, 70 * count);
    ++count;
  }
  EXPECT_EQ(count, 7);  // 7 * 70 = 490 <= 512 cells
}

}  // namespace
}  // namespace rummage
