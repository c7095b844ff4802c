// The straightforward packer: same placement rule as Packer, but it asks the octree about every cell of every
// candidate position. It is the yardstick for the precomputed Packer (benchmark ratio) and its test oracle.
#pragma once

#include <array>
#include <vector>

#include "inference/packing.h"
#include "inference/unobserved_space.h"

namespace rummage {

class ReferencePacker {
 public:
  ReferencePacker(const UnobservedSpace& space, const std::vector<std::array<double, 3>>& template_sizes);
  void Reset();
  bool TryPlace(int type, Placement* placement);

 private:
  bool Fits(int i, int j, int fx, int fy, int fz) const;

  const UnobservedSpace& space_;
  std::array<int, 3> cells_;
  std::vector<std::array<int, 3>> templates_;
  std::vector<bool> taken_;  // columns used by objects packed so far
};

}  // namespace rummage
