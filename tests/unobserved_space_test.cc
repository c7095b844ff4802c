#include "inference/unobserved_space.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "core/random.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

ContainerGeometry Shelf() { return ContainerGeometry{"shelf", {0.30, 0.20, 0.10}, 0.01}; }

TEST(UnobservedSpaceTest, StartsAllUnknown) {
  const UnobservedSpace space(Shelf());
  const OccupancyGrid grid = space.ToGrid();
  EXPECT_EQ(grid.cells(), (std::array<int, 3>{30, 20, 10}));
  EXPECT_EQ(grid.CountUnknown(), 30u * 20u * 10u);
}

TEST(UnobservedSpaceTest, FreeTakesWholeCellsOccupiedTakesTouchedCells) {
  UnobservedSpace space(Shelf());
  space.MarkFree(Box3{{0.0, 0.0, 0.0}, {0.105, 0.05, 0.10}});      // x cells 0..9 entirely inside
  space.MarkOccupied(Box3{{0.205, 0.10, 0.0}, {0.215, 0.11, 0.02}});  // touches x cells 20 and 21
  EXPECT_EQ(space.CellAt(9, 0, 0), CellState::kFree);
  EXPECT_EQ(space.CellAt(10, 0, 0), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(20, 10, 1), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(21, 10, 1), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(22, 10, 1), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(20, 10, 2), CellState::kUnknown);
}

TEST(UnobservedSpaceTest, LaterObservationOverridesEarlier) {
  UnobservedSpace space(Shelf());
  const Box3 object{{0.10, 0.10, 0.0}, {0.15, 0.15, 0.05}};
  space.MarkOccupied(object);
  EXPECT_EQ(space.CellAt(12, 12, 2), CellState::kOccupied);
  space.MarkFree(object);  // the object was removed
  EXPECT_EQ(space.CellAt(12, 12, 2), CellState::kFree);
}

TEST(UnobservedSpaceTest, DenseGridAgreesWithCellByCellOctreeLookupsOnRandomUpdates) {
  Rng rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    UnobservedSpace space(Shelf());
    for (int u = 0; u < 8; ++u) {
      Box3 box;
      for (int k = 0; k < 3; ++k) {
        const double extent = Shelf().interior[k];
        const double a = rng.Uniform() * extent, b = rng.Uniform() * extent;
        box.min[k] = std::min(a, b);
        box.max[k] = std::max(a, b) + 1e-3;
      }
      if (rng.Uniform() < 0.5) {
        space.MarkFree(box);
      } else {
        space.MarkOccupied(box);
      }
    }
    const OccupancyGrid grid = space.ToGrid();
    for (int k = 0; k < 10; ++k) {
      for (int j = 0; j < 20; ++j) {
        for (int i = 0; i < 30; ++i) {
          ASSERT_EQ(grid.at(i, j, k), space.CellAt(i, j, k)) << "trial " << trial << " cell " << i << "," << j << "," << k;
        }
      }
    }
  }
}

TEST(UnobservedSpaceTest, PointCloudRaysClearFreeSpaceAndLeaveSpaceBehindUnknown) {
  UnobservedSpace space(Shelf());
  // Sensor in front of the opening (y < 0) looking straight in; the ray ends on an object surface at y = 0.105.
  const Eigen::Vector3d origin(0.155, -0.30, 0.055);
  space.InsertPointCloud({Eigen::Vector3d(0.155, 0.105, 0.055)}, origin, 2.0);
  EXPECT_EQ(space.CellAt(15, 2, 5), CellState::kFree);       // in front of the hit
  EXPECT_EQ(space.CellAt(15, 10, 5), CellState::kOccupied);  // the hit cell
  EXPECT_EQ(space.CellAt(15, 15, 5), CellState::kUnknown);   // behind the object
  const OccupancyGrid grid = space.ToGrid();
  EXPECT_EQ(grid.at(15, 2, 5), CellState::kFree);
  EXPECT_EQ(grid.at(15, 10, 5), CellState::kOccupied);
  EXPECT_EQ(grid.at(15, 15, 5), CellState::kUnknown);
}

// The clipped insertion must leave every interior cell exactly as OctoMap's own insertPointCloud does (state and
// log-odds), over several looks in a row, on random containers, sensors and clouds: hits inside the interior, on
// its walls, beyond its back, far outside it, and rays longer than the maximum range.
TEST(UnobservedSpaceTest, ClippedPointCloudInsertionEqualsOctomapsOnEveryInteriorCell) {
  Rng rng(2013);
  size_t known = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const double resolution = trial % 2 == 0 ? 0.02 : 0.01;
    const ContainerGeometry geometry{"random", {0.2 + 0.4 * rng.Uniform(), 0.2 + 0.2 * rng.Uniform(),
                                                0.1 + 0.25 * rng.Uniform()}, resolution};
    UnobservedSpace clipped(geometry), reference(geometry);
    for (int look = 0; look < 3; ++look) {
      const Eigen::Vector3d origin(geometry.interior[0] * (rng.Uniform() * 2.0 - 0.5), -0.3 - 1.5 * rng.Uniform(),
                                   geometry.interior[2] * (rng.Uniform() * 4.0 - 1.0));
      std::vector<Eigen::Vector3d> points;
      for (int n = 0; n < 3000; ++n) {
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) p[k] = geometry.interior[k] * (rng.Uniform() * 1.6 - 0.3);
        if (n % 5 == 0) p.y() = geometry.interior[1] * (1.0 + 2.0 * rng.Uniform());  // behind the back wall
        if (n % 7 == 0) p = origin + (p - origin) * 10.0;                              // beyond max_range
        points.push_back(p);
      }
      const double max_range = 0.5 + 2.0 * rng.Uniform();
      clipped.InsertPointCloud(points, origin, max_range);
      reference.InsertPointCloudUnclipped(points, origin, max_range);
      const auto cells = geometry.Cells();
      const OccupancyGrid clipped_grid = clipped.ToGrid(), reference_grid = reference.ToGrid();
      for (int k = 0; k < cells[2]; ++k) {
        for (int j = 0; j < cells[1]; ++j) {
          for (int i = 0; i < cells[0]; ++i) {
            const CellState state = reference.CellAt(i, j, k);
            ASSERT_EQ(clipped_grid.at(i, j, k), reference_grid.at(i, j, k));
            ASSERT_EQ(clipped.CellAt(i, j, k), state) << "trial " << trial << " look " << look << " cell " << i << ","
                                                      << j << "," << k;
            if (state == CellState::kUnknown) continue;
            ++known;
            const double x = (i + 0.5) * resolution, y = (j + 0.5) * resolution, z = (k + 0.5) * resolution;
            ASSERT_EQ(clipped.octree().search(x, y, z)->getLogOdds(), reference.octree().search(x, y, z)->getLogOdds());
          }
        }
      }
    }
  }
  EXPECT_GT(known, 10000u) << "the random clouds must reach into the interiors for the comparison to mean much";
}

TEST(UnobservedSpaceTest, RejectsImpossibleGeometry) {
  testing::ExpectInputError([] { UnobservedSpace(ContainerGeometry{"flat", {0.3, 0.2, 0.0}, 0.01}); },
                            {"flat", "interior", "positive"});
  testing::ExpectInputError([] { UnobservedSpace(ContainerGeometry{"tiny", {0.3, 0.005, 0.1}, 0.01}); },
                            {"tiny", "smaller than one cell"});
  testing::ExpectInputError([] { UnobservedSpace(ContainerGeometry{"huge", {9.0, 0.2, 0.1}, 0.01}); },
                            {"huge", "too many cells"});
}

}  // namespace
}  // namespace rummage
