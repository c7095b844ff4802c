// The documented occlusion model of the shelf world, shared by the world (ground truth) and by policies that
// predict what a removal would reveal from sampled configurations.
//
// The paper's "visible front layer": lines of sight enter through the container's opening (y = 0) and run
// straight back (+y), one per column of cells across the opening (x = (i + 0.5) r). A line of sight stops at the
// first object whose x range [min, max) contains its x (half-open, so objects standing side by side leave
// no gap between them), whatever the object's height (shelves are seen from their
// own level, so an object hides everything behind it across its width); that object is then seen. The vertical
// slab of the column in front of it is observed free over the container's full height (nothing floats, nothing
// is stacked); everything behind it stays unknown.
#pragma once

#include <vector>

#include "core/box.h"

namespace rummage {

struct FrontViewGrid {
  int nx = 0;             // lines of sight across the opening
  double resolution = 0.01;
  double depth = 0.0;     // back wall at y = depth
};

struct RayHit {
  int box = -1;        // index into the boxes given, -1 = reached the back wall
  double y = 0.0;      // where the line of sight stops
};

// First box hit along line of sight `ray`, skipping ignored ones (ignore may be empty).
RayHit CastOneRay(const FrontViewGrid& grid, int ray, const std::vector<Box3>& boxes, const std::vector<bool>& ignore);

// One hit per line of sight.
std::vector<RayHit> CastFrontRays(const FrontViewGrid& grid, const std::vector<Box3>& boxes,
                                  const std::vector<bool>& ignore = {});

// The removal rule of both worlds: objects leave through the opening, so `front` keeps `object` in place when it
// stands closer to the opening and their x ranges overlap (touching does not count).
inline bool BlocksRemoval(const Box3& front, const Box3& object) {
  return front.min[1] < object.min[1] && front.min[0] < object.max[0] - 1e-9 && object.min[0] < front.max[0] - 1e-9;
}

// The lines of sight through one box's front face (the ones a removal of that box opens); rays is cleared first.
void RaysThroughFace(const FrontViewGrid& grid, const Box3& box, std::vector<int>* rays);

}  // namespace rummage
