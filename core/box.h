// Axis-aligned boxes, the geometry vocabulary shared by the worlds and the inference core.
#pragma once

#include <algorithm>
#include <array>

namespace rummage {

struct Box3 {
  std::array<double, 3> min = {0.0, 0.0, 0.0};
  std::array<double, 3> max = {0.0, 0.0, 0.0};

  bool IsEmpty() const { return !(max[0] > min[0] && max[1] > min[1] && max[2] > min[2]); }
  double Volume() const {
    return IsEmpty() ? 0.0 : (max[0] - min[0]) * (max[1] - min[1]) * (max[2] - min[2]);
  }
  // True when the interiors overlap (touching faces do not count).
  bool Overlaps(const Box3& other) const {
    for (int k = 0; k < 3; ++k) {
      if (!(min[k] < other.max[k] && other.min[k] < max[k])) return false;
    }
    return true;
  }
  bool Contains(const Box3& other, double tolerance = 1e-9) const {
    for (int k = 0; k < 3; ++k) {
      if (other.min[k] < min[k] - tolerance || other.max[k] > max[k] + tolerance) return false;
    }
    return true;
  }
};

}  // namespace rummage
