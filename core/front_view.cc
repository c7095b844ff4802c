#include "core/front_view.h"

#include <algorithm>
#include <cmath>

namespace rummage {

RayHit CastOneRay(const FrontViewGrid& grid, int ray, const std::vector<Box3>& boxes, const std::vector<bool>& ignore) {
  const double x = (ray + 0.5) * grid.resolution;
  RayHit hit{-1, grid.depth};
  for (size_t b = 0; b < boxes.size(); ++b) {
    if (!ignore.empty() && ignore[b]) continue;
    const Box3& box = boxes[b];
    if (x >= box.min[0] && x < box.max[0] && box.min[1] < hit.y) hit = {static_cast<int>(b), std::max(0.0, box.min[1])};
  }
  return hit;
}

std::vector<RayHit> CastFrontRays(const FrontViewGrid& grid, const std::vector<Box3>& boxes,
                                  const std::vector<bool>& ignore) {
  std::vector<RayHit> hits(static_cast<size_t>(grid.nx));
  for (int ray = 0; ray < grid.nx; ++ray) hits[static_cast<size_t>(ray)] = CastOneRay(grid, ray, boxes, ignore);
  return hits;
}

void RaysThroughFace(const FrontViewGrid& grid, const Box3& box, std::vector<int>* rays) {
  rays->clear();
  const double r = grid.resolution;
  const int i0 = std::max(0, static_cast<int>(std::floor(box.min[0] / r)));
  const int i1 = std::min(grid.nx - 1, static_cast<int>(std::ceil(box.max[0] / r)));
  for (int i = i0; i <= i1; ++i) {
    const double x = (i + 0.5) * r;
    if (x >= box.min[0] && x < box.max[0]) rays->push_back(i);
  }
}

}  // namespace rummage
