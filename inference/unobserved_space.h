// What has and has not been seen inside one container, kept in an OctoMap octree over the interior
// (paper Sec. III: "the remaining unobserved space is represented by an octree").
//
// Cells never touched by an observation are unknown: that is where unobserved objects can be.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/box.h"
#include "inference/container.h"
#include "inference/occupancy_grid.h"

namespace octomap {
class OcTree;
}

namespace rummage {

class UnobservedSpace {
 public:
  explicit UnobservedSpace(const ContainerGeometry& geometry);  // throws InputError on invalid geometry
  ~UnobservedSpace();
  UnobservedSpace(UnobservedSpace&&) noexcept;
  UnobservedSpace& operator=(UnobservedSpace&&) noexcept;
  UnobservedSpace(const UnobservedSpace& other);

  // Box updates, in the container frame, for worlds that know geometry exactly (the shelf simulator).
  // Free: every cell lying entirely inside the box becomes known free (so partly seen cells stay unknown).
  // Occupied: every cell the box overlaps becomes known occupied (so no packed object can touch it).
  // Both are definitive and override earlier states: a removed object's cells can later be marked free.
  void MarkFree(const Box3& box);
  void MarkOccupied(const Box3& box);
  // Many boxes at once, free ones first, then occupied ones (so an object's cells win over a gap next to it);
  // the octree's inner nodes are updated once at the end.
  void MarkBoxes(const std::vector<Box3>& free, const std::vector<Box3>& occupied);

  // Sensor update for rendering worlds: rays from origin (container frame) to each point mark free space, the
  // end points are occupied; rays longer than max_range mark only free space up to max_range. Exactly OctoMap's
  // insertPointCloud for the interior's cells (the same rays, the same keys, occupied winning over free), but only
  // the keys in or next to the interior are collected and updated: most of a ray runs outside the container, and
  // collecting its keys was most of an observation's time.
  void InsertPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin, double max_range);
  // OctoMap's own insertPointCloud over the whole ray, the reference the one above is tested against.
  void InsertPointCloudUnclipped(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                                 double max_range);

  // State of every cell of the interior, built by visiting only the octree's known leaves.
  OccupancyGrid ToGrid() const;
  // State of one cell, by an octree lookup (the straightforward path, for reference packers and tests).
  CellState CellAt(int i, int j, int k) const;

  const ContainerGeometry& geometry() const { return geometry_; }
  const octomap::OcTree& octree() const { return *tree_; }

 private:
  void SetCellsInBox(const Box3& box, bool occupied);  // leaves only; callers update inner nodes

  ContainerGeometry geometry_;
  std::array<int, 3> cells_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace rummage
