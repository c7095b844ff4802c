#include "inference/unobserved_space.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rummage {

UnobservedSpace::UnobservedSpace(const ContainerGeometry& geometry) : geometry_(geometry) {
  if (const std::optional<OptionProblem> problem = geometry_.Problem()) {
    throw InputError(geometry_.name, "interior", problem->message);  // the geometry as a whole: sizes and resolution
  }
  cells_ = geometry_.Cells();
  tree_ = std::make_unique<octomap::OcTree>(geometry_.resolution);
}

UnobservedSpace::~UnobservedSpace() = default;
UnobservedSpace::UnobservedSpace(UnobservedSpace&&) noexcept = default;
UnobservedSpace& UnobservedSpace::operator=(UnobservedSpace&&) noexcept = default;
UnobservedSpace::UnobservedSpace(const UnobservedSpace& other)
    : geometry_(other.geometry_), cells_(other.cells_), tree_(std::make_unique<octomap::OcTree>(*other.tree_)) {}

void UnobservedSpace::MarkFree(const Box3& box) { MarkBoxes({box}, {}); }
void UnobservedSpace::MarkOccupied(const Box3& box) { MarkBoxes({}, {box}); }

void UnobservedSpace::MarkBoxes(const std::vector<Box3>& free, const std::vector<Box3>& occupied, BoxCells cells) {
  for (const Box3& box : free) SetCellsInBox(box, false, cells);
  for (const Box3& box : occupied) SetCellsInBox(box, true, cells);
  tree_->updateInnerOccupancy();
}

void UnobservedSpace::SetCellsInBox(const Box3& box, bool occupied, BoxCells cells) {
  const double r = geometry_.resolution;
  constexpr double kSlack = 1e-9;
  const double occupied_slack = cells == BoxCells::kOverlapped ? kSlack : 0.5;  // kByCentre: more than half a cell
  std::array<int, 3> lo{}, hi{};  // half-open cell ranges
  for (int k = 0; k < 3; ++k) {
    if (occupied) {
      lo[k] = static_cast<int>(std::floor(box.min[k] / r + occupied_slack));
      hi[k] = static_cast<int>(std::ceil(box.max[k] / r - occupied_slack));
    } else {  // cells entirely inside
      lo[k] = static_cast<int>(std::ceil(box.min[k] / r - kSlack));
      hi[k] = static_cast<int>(std::floor(box.max[k] / r + kSlack));
    }
    lo[k] = std::max(lo[k], 0);
    hi[k] = std::min(hi[k], cells_[k]);
    if (lo[k] >= hi[k]) return;
  }
  const float value = occupied ? tree_->getClampingThresMaxLog() : tree_->getClampingThresMinLog();
  for (int k = lo[2]; k < hi[2]; ++k) {
    for (int j = lo[1]; j < hi[1]; ++j) {
      for (int i = lo[0]; i < hi[0]; ++i) {
        const octomap::point3d centre((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r);
        tree_->setNodeValue(centre, value, /*lazy_eval=*/true);
      }
    }
  }
}

namespace {

octomap::point3d ToPoint(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
}

// Whether the segment a-b meets the axis-aligned box [lo, hi] (slab test).
bool SegmentMeetsBox(const octomap::point3d& a, const octomap::point3d& b, const std::array<double, 3>& lo,
                     const std::array<double, 3>& hi) {
  double enter = 0.0, leave = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double from = a(k), delta = b(k) - a(k);
    if (std::abs(delta) < 1e-12) {
      if (from < lo[k] || from > hi[k]) return false;
      continue;
    }
    double t0 = (lo[k] - from) / delta, t1 = (hi[k] - from) / delta;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

}  // namespace

bool UnobservedSpace::OnInteriorSurface(const Eigen::Vector3d& point) const {
  const double tolerance = 0.1 * geometry_.resolution;  // depth reconstruction lands within a millimetre
  for (int k = 0; k < 3; ++k) {
    if (std::abs(point[k]) <= tolerance || std::abs(point[k] - geometry_.interior[k]) <= tolerance) return true;
  }
  return false;
}

void UnobservedSpace::InsertPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                                       double max_range, SensorRule rule) {
  // The interior's keys, one cell wider on every side (so rounding at its faces cannot lose a key), and a box two
  // cells wider still for the cheap test of whether a ray comes near at all.
  const double r = geometry_.resolution;
  std::array<double, 3> lo{}, hi{};
  octomap::OcTreeKey key_lo, key_hi;
  for (int k = 0; k < 3; ++k) {
    key_lo[k] = tree_->coordToKey(-0.5 * r);
    key_hi[k] = tree_->coordToKey((cells_[k] + 0.5) * r);
    lo[k] = -3.0 * r;
    hi[k] = (cells_[k] + 3.0) * r;
  }
  const auto near = [&](const octomap::OcTreeKey& key) {
    return key[0] >= key_lo[0] && key[0] <= key_hi[0] && key[1] >= key_lo[1] && key[1] <= key_hi[1] &&
           key[2] >= key_lo[2] && key[2] <= key_hi[2];
  };
  // As OctoMap's computeUpdate (no bounding box, no discretisation), float arithmetic included.
  const octomap::point3d sensor = ToPoint(origin);
  octomap::KeySet free_cells, occupied_cells;
  octomap::KeyRay ray;
  for (const Eigen::Vector3d& point : points) {
    const octomap::point3d p = ToPoint(point);
    const bool hit = max_range < 0.0 || (p - sensor).norm() <= max_range;
    const octomap::point3d end = hit ? p : sensor + (p - sensor).normalized() * static_cast<float>(max_range);
    if (!SegmentMeetsBox(sensor, end, lo, hi)) continue;
    if (tree_->computeRayKeys(sensor, end, ray)) {
      for (const octomap::OcTreeKey& key : ray) {
        if (near(key)) free_cells.insert(key);
      }
    }
    octomap::OcTreeKey key;
    if (hit && tree_->coordToKeyChecked(p, key) && near(key)) {
      // Under the conservative rule a hit on the container itself (floor, sides, back, top) ends in a cell seen up
      // to that surface: free like the cells before it, unless it borders unseen space.
      (rule == SensorRule::kConservative && OnInteriorSurface(point) ? free_cells : occupied_cells).insert(key);
    }
  }
  // A neighbour that stays unseen: inside the interior, in no ray (end cells count as seen: the cell in front of a
  // surface is wholly in view), and not known from before.
  const auto unseen = [&](octomap::OcTreeKey key) {
    for (int k = 0; k < 3; ++k) {
      if (key[k] <= key_lo[k] || key[k] >= key_hi[k]) return false;  // outside the interior: a wall, not space
    }
    return !free_cells.count(key) && !occupied_cells.count(key) && tree_->search(key) == nullptr;
  };
  const auto borders_unseen = [&](const octomap::OcTreeKey& key) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const int step : {-1, 1}) {
        octomap::OcTreeKey neighbour = key;
        neighbour[axis] = static_cast<octomap::key_type>(neighbour[axis] + step);
        if (unseen(neighbour)) return true;
      }
    }
    return false;
  };
  std::vector<octomap::OcTreeKey> newly_free;
  for (const octomap::OcTreeKey& key : free_cells) {
    if (occupied_cells.count(key)) continue;
    if (rule == SensorRule::kConservative && borders_unseen(key)) continue;
    newly_free.push_back(key);  // decided on the map as it was before this cloud, then applied
  }
  for (const octomap::OcTreeKey& key : newly_free) tree_->updateNode(key, false);
  if (rule == SensorRule::kConservative) return;  // end cells are left as they were
  for (const octomap::OcTreeKey& key : occupied_cells) tree_->updateNode(key, true);
}

void UnobservedSpace::InsertPointCloudUnclipped(const std::vector<Eigen::Vector3d>& points,
                                                const Eigen::Vector3d& origin, double max_range) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  const octomap::point3d sensor(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                static_cast<float>(origin.z()));
  tree_->insertPointCloud(cloud, sensor, max_range);
}

OccupancyGrid UnobservedSpace::ToGrid() const {
  OccupancyGrid grid(cells_, geometry_.resolution);
  const double r = geometry_.resolution;
  const octomap::point3d lo(0.0f, 0.0f, 0.0f);
  const octomap::point3d hi(static_cast<float>((cells_[0] - 0.5) * r), static_cast<float>((cells_[1] - 0.5) * r),
                            static_cast<float>((cells_[2] - 0.5) * r));
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    // A pruned leaf is a cube of several cells: paint all of them that lie in the interior.
    const double half = 0.5 * it.getSize();
    const octomap::point3d c = it.getCoordinate();
    const CellState state = tree_->isNodeOccupied(*it) ? CellState::kOccupied : CellState::kFree;
    std::array<int, 3> from{}, to{};
    const std::array<double, 3> centre = {c.x(), c.y(), c.z()};
    for (int k = 0; k < 3; ++k) {
      from[k] = std::max(0, static_cast<int>((centre[k] - half) / r + 0.5));
      to[k] = std::min(cells_[k], static_cast<int>((centre[k] + half) / r + 0.5));
    }
    for (int k = from[2]; k < to[2]; ++k) {
      for (int j = from[1]; j < to[1]; ++j) {
        for (int i = from[0]; i < to[0]; ++i) grid.set(i, j, k, state);
      }
    }
  }
  return grid;
}

CellState UnobservedSpace::CellAt(int i, int j, int k) const {
  const double r = geometry_.resolution;
  const octomap::OcTreeNode* node = tree_->search((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r);
  if (node == nullptr) return CellState::kUnknown;
  return tree_->isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree;
}

}  // namespace rummage
