#include "inference/unobserved_space.h"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <iostream>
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

TEST(UnobservedSpaceTest, FreeTakesWholeCellsOccupiedTakesTouchedOrCentredCells) {
  UnobservedSpace space(Shelf());
  space.MarkFree(Box3{{0.0, 0.0, 0.0}, {0.105, 0.05, 0.10}});      // x cells 0..9 entirely inside
  space.MarkOccupied(Box3{{0.205, 0.10, 0.0}, {0.215, 0.11, 0.02}});  // touches x cells 20 and 21
  EXPECT_EQ(space.CellAt(9, 0, 0), CellState::kFree);
  EXPECT_EQ(space.CellAt(10, 0, 0), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(20, 10, 1), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(21, 10, 1), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(22, 10, 1), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(20, 10, 2), CellState::kUnknown);
  // By centre: a box from 0.205 to 0.2855 holds the centres of x cells 21..28 (0.215 .. 0.285), not 20 or 29.
  space.MarkBoxes({}, {Box3{{0.205, 0.15, 0.0}, {0.2855, 0.16, 0.02}}}, UnobservedSpace::BoxCells::kByCentre);
  EXPECT_EQ(space.CellAt(20, 15, 0), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(21, 15, 0), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(28, 15, 0), CellState::kOccupied);
  EXPECT_EQ(space.CellAt(29, 15, 0), CellState::kUnknown);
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
  space.InsertPointCloud({Eigen::Vector3d(0.155, 0.105, 0.055)}, origin, 2.0, UnobservedSpace::SensorRule::kOctomap);
  EXPECT_EQ(space.CellAt(15, 2, 5), CellState::kFree);       // in front of the hit
  EXPECT_EQ(space.CellAt(15, 10, 5), CellState::kOccupied);  // the hit cell
  EXPECT_EQ(space.CellAt(15, 15, 5), CellState::kUnknown);   // behind the object
  const OccupancyGrid grid = space.ToGrid();
  EXPECT_EQ(grid.at(15, 2, 5), CellState::kFree);
  EXPECT_EQ(grid.at(15, 10, 5), CellState::kOccupied);
  EXPECT_EQ(grid.at(15, 15, 5), CellState::kUnknown);
}

// A lone ray sees only a sliver of each cell it crosses: with the conservative rule they stay unknown (their sides
// are unseen), and its end cell, a surface of something, is left unknown; OctoMap's rule marks it occupied.
TEST(UnobservedSpaceTest, TheConservativeRuleLeavesPartlySeenAndEndCellsUnknown) {
  UnobservedSpace space(Shelf());
  space.InsertPointCloud({Eigen::Vector3d(0.155, 0.105, 0.055)}, Eigen::Vector3d(0.155, -0.30, 0.055), 2.0);
  EXPECT_EQ(space.CellAt(15, 2, 5), CellState::kUnknown);
  EXPECT_EQ(space.CellAt(15, 10, 5), CellState::kUnknown);
  // A point reconstructed just above the floor plane: OctoMap's rule makes a floor cell occupied.
  const Eigen::Vector3d sensor(0.155, -0.30, 0.155), floor_point(0.155, 0.105, 1e-5);
  UnobservedSpace octomap_rule(Shelf()), conservative(Shelf());
  octomap_rule.InsertPointCloud({floor_point}, sensor, 2.0, UnobservedSpace::SensorRule::kOctomap);
  conservative.InsertPointCloud({floor_point}, sensor, 2.0);
  EXPECT_EQ(octomap_rule.CellAt(15, 10, 0), CellState::kOccupied);
  EXPECT_NE(conservative.CellAt(15, 10, 0), CellState::kOccupied);  // the floor; unknown beside a lone ray
  // A dense fan of rays onto the floor: the floor cells they end in are seen, free, not left unknown.
  std::vector<Eigen::Vector3d> floor;
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 200; ++j) floor.emplace_back(0.0005 + 0.001 * i, 0.0005 + 0.001 * j, 2e-4 * ((i + j) % 3 - 1));
  }
  UnobservedSpace seen_floor(Shelf());
  seen_floor.InsertPointCloud(floor, Eigen::Vector3d(0.15, -0.10, 0.08), 2.0);
  EXPECT_EQ(seen_floor.CellAt(15, 10, 0), CellState::kFree);
  EXPECT_EQ(seen_floor.CellAt(15, 10, 1), CellState::kFree);  // rays to the floor further back cross it
  EXPECT_EQ(seen_floor.CellAt(15, 10, 5), CellState::kUnknown);  // above every ray
  // A detected object's cells (MarkOccupied) stay known when rays end on it.
  UnobservedSpace detected(Shelf());
  detected.MarkOccupied(Box3{{0.12, 0.10, 0.0}, {0.19, 0.17, 0.08}});
  detected.InsertPointCloud({Eigen::Vector3d(0.155, 0.1, 0.055)}, Eigen::Vector3d(0.155, -0.30, 0.055), 2.0);
  EXPECT_EQ(detected.CellAt(15, 10, 5), CellState::kOccupied);
}

// A box occluder in a container, seen from in front and above through a dense, exactly ray-cast cloud. OctoMap's
// rule marks free many cells that are partly in the occluder's shadow (cells rays only clip); SensorRule::kConservative
// must leave almost all of them unknown (those whose centre is hidden above all) and keep most cells that are
// wholly in view free.
TEST(UnobservedSpaceTest, CellsPartlyInAShadowStayUnknown) {
  const ContainerGeometry geometry{"shadow", {0.40, 0.30, 0.24}, 0.02};
  const Eigen::Vector3d sensor(0.20, -0.60, 0.22);
  const Eigen::Vector3d occluder_lo(0.12, 0.04, 0.0), occluder_hi(0.26, 0.10, 0.12);
  // Where the segment from the sensor along d (|d| = 1) first meets the box [lo, hi], or infinity.
  const auto enter = [](const Eigen::Vector3d& from, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        if (from[a] < lo[a] || from[a] > hi[a]) return std::numeric_limits<double>::infinity();
        continue;
      }
      double u = (lo[a] - from[a]) / d[a], v = (hi[a] - from[a]) / d[a];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u);
      t1 = std::min(t1, v);
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
  };
  const Eigen::Vector3d interior(geometry.interior[0], geometry.interior[1], geometry.interior[2]);
  std::vector<Eigen::Vector3d> points;
  for (int u = 0; u <= 400; ++u) {
    for (int v = 0; v <= 300; ++v) {  // aim at the back wall; the ray ends at the occluder or the interior's faces
      const Eigen::Vector3d aim(interior.x() * u / 400.0, interior.y(), interior.z() * v / 300.0);
      const Eigen::Vector3d d = (aim - sensor).normalized();
      const double through = enter(sensor, d, Eigen::Vector3d(0, 0, 0), interior);  // through the opening
      if (!std::isfinite(through)) continue;
      double exit = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {  // leaving the interior through a face
        if (d[a] > 1e-12) exit = std::min(exit, (interior[a] - sensor[a]) / d[a]);
        if (d[a] < -1e-12) exit = std::min(exit, -sensor[a] / d[a]);
      }
      points.push_back(sensor + d * std::min(exit, enter(sensor, d, occluder_lo, occluder_hi)));
    }
  }
  const auto hidden = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector3d d = q - sensor;
    return enter(sensor, d.normalized(), occluder_lo, occluder_hi) < d.norm() - 1e-9;
  };
  UnobservedSpace octomap_rule(geometry), partly_unknown(geometry);
  octomap_rule.InsertPointCloud(points, sensor, 5.0, UnobservedSpace::SensorRule::kOctomap);
  partly_unknown.InsertPointCloud(points, sensor, 5.0, UnobservedSpace::SensorRule::kConservative);
  int partly_hidden_free_octomap = 0, partly_hidden_free = 0, wholly_seen = 0, wholly_seen_free = 0;
  int centre_hidden_free_octomap = 0, centre_hidden_free = 0;
  const auto cells = geometry.Cells();
  for (int k = 0; k < cells[2]; ++k) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int i = 0; i < cells[0]; ++i) {
        int hidden_samples = 0, in_occluder = 0;
        for (int s = 0; s < 27; ++s) {  // 3 x 3 x 3 samples spanning the cell
          const Eigen::Vector3d q((i + 0.05 + 0.45 * (s % 3)) * 0.02, (j + 0.05 + 0.45 * (s / 3 % 3)) * 0.02,
                                  (k + 0.05 + 0.45 * (s / 9)) * 0.02);
          hidden_samples += hidden(q);
          in_occluder += (q.array() >= occluder_lo.array()).all() && (q.array() <= occluder_hi.array()).all();
        }
        if (in_occluder > 0) continue;
        const Eigen::Vector3d centre((i + 0.5) * 0.02, (j + 0.5) * 0.02, (k + 0.5) * 0.02);
        const bool free_octomap = octomap_rule.CellAt(i, j, k) == CellState::kFree;
        const bool free_now = partly_unknown.CellAt(i, j, k) == CellState::kFree;
        if (hidden(centre)) {
          centre_hidden_free_octomap += free_octomap;
          centre_hidden_free += free_now;
        }
        if (hidden_samples > 0) {
          partly_hidden_free_octomap += free_octomap;
          partly_hidden_free += free_now;
        } else if (free_octomap) {
          ++wholly_seen;
          wholly_seen_free += free_now;
        }
      }
    }
  }
  std::cout << "partly hidden cells marked free: OctoMap's rule " << partly_hidden_free_octomap << ", kUnknown "
            << partly_hidden_free << " (centre hidden: " << centre_hidden_free_octomap << ", " << centre_hidden_free
            << "); wholly seen free cells kept free " << wholly_seen_free << " of " << wholly_seen << "\n";
  EXPECT_GT(partly_hidden_free_octomap, 20);
  EXPECT_LT(partly_hidden_free, partly_hidden_free_octomap / 4);
  EXPECT_LE(centre_hidden_free, centre_hidden_free_octomap / 10);
  EXPECT_GT(wholly_seen_free, wholly_seen * 8 / 10);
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
      clipped.InsertPointCloud(points, origin, max_range, UnobservedSpace::SensorRule::kOctomap);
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
  // Sizes whose cell count does not fit an int (found by the container fuzzer: 0.40e55 m high) are refused the same
  // way, not converted with undefined behaviour.
  testing::ExpectInputError([] { UnobservedSpace(ContainerGeometry{"vast", {5.8, 0.4, 0.4e55}, 0.01}); },
                            {"vast", "too many cells"});
  const std::string file = testing::SourcePath("tests/fuzz/regressions/container-interior-1e54.json");
  testing::ExpectInputError([&] { ContainerDescription::Load(file); }, {file, "too many cells"});
}

}  // namespace
}  // namespace rummage
