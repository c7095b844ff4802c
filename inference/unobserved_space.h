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
  // Occupied: with BoxCells::kOverlapped every cell the box overlaps becomes known occupied (so no packed object
  // can touch it); with kByCentre every cell whose centre it holds.
  // Both are definitive and override earlier states: a removed object's cells can later be marked free.
  //
  // kOverlapped suits exact boxes (the shelf world). Boxes of objects posed by physics (the rendered world) stand
  // off the grid, and a hidden object in the gap between two detected ones has a gap as wide as itself: with
  // kOverlapped its neighbours' boxes took a cell on each side, the cell-sized template no longer fitted, and
  // Sim+Geom put P = 0 on the container that held the cup (`rummage bench audit`, 46 % of its decisions with a cup
  // hidden on the rendered paper suite). kByCentre leaves such a gap as many cells as it is wide.
  enum class BoxCells { kOverlapped, kByCentre };
  void MarkFree(const Box3& box);
  void MarkOccupied(const Box3& box);
  // Many boxes at once, free ones first, then occupied ones (so an object's cells win over a gap next to it);
  // the octree's inner nodes are updated once at the end.
  void MarkBoxes(const std::vector<Box3>& free, const std::vector<Box3>& occupied,
                 BoxCells cells = BoxCells::kOverlapped);

  // How a cloud's rays update the map. kOctomap is OctoMap's insertPointCloud. kConservative differs in two ways,
  // both found with `rummage bench audit` on the rendered paper suite, where a hidden cup's own place was ruled out
  // at most of Sim+Geom's decisions:
  // - A ray marks free every cell it passes through, also one it only clips while the rest of the cell is hidden
  //   (behind an occluder's edge, in the empty corner of a round object's bounding box). Such a cell stays unknown
  //   while one of its six neighbours in the interior is unseen (in no ray, and unknown before): the sensor
  //   counterpart of MarkFree's "partly seen cells stay unknown".
  // - A ray's end cell holds a surface. On the container itself (within a tenth of a cell of the interior's floor,
  //   sides, back or top) the cell is seen up to it: free, as the cells before it (under the rule above). On
  //   anything else it is a detected object (the detection marks its box occupied) or the visible sliver of an
  //   object too little of which showed to be recognised: the cell is left as it was, so an unrecognised object's
  //   place stays unknown, where the packer may put a hidden object. (Marked occupied, such slivers ruled out the
  //   very place a barely visible cup stood, and floor points reconstructed just above z = 0 made bands of occupied
  //   floor cells.) Only unknown cells matter to the packer; free and occupied are both known.
  enum class SensorRule { kOctomap, kConservative };
  // Sensor update for rendering worlds: rays from origin (container frame) to each point mark free space, the
  // end points are occupied; rays longer than max_range mark only free space up to max_range. With
  // SensorRule::kOctomap exactly OctoMap's insertPointCloud for the interior's cells (the same rays, the same keys,
  // occupied winning over free), but only the keys in or next to the interior are collected and updated: most of a
  // ray runs outside the container, and collecting its keys was most of an observation's time.
  void InsertPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin, double max_range,
                        SensorRule rule = SensorRule::kConservative);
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
  void SetCellsInBox(const Box3& box, bool occupied, BoxCells cells);  // leaves only; callers update inner nodes
  // Within a tenth of a cell of the plane of one of the interior's six faces.
  bool OnInteriorSurface(const Eigen::Vector3d& point) const;

  ContainerGeometry geometry_;
  std::array<int, 3> cells_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace rummage
