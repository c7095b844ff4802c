#include "inference/reference_packer.h"

namespace rummage {

ReferencePacker::ReferencePacker(const UnobservedSpace& space, const std::vector<std::array<double, 3>>& template_sizes)
    : space_(space), cells_(space.geometry().Cells()) {
  for (const auto& size : template_sizes) templates_.push_back(TemplateCells(size, space.geometry().resolution));
  Reset();
}

void ReferencePacker::Reset() { taken_.assign(static_cast<size_t>(cells_[0]) * cells_[1], false); }

bool ReferencePacker::Fits(int i0, int j0, int fx, int fy, int fz) const {
  for (int j = j0; j < j0 + fy; ++j) {
    for (int i = i0; i < i0 + fx; ++i) {
      if (taken_[static_cast<size_t>(j) * cells_[0] + i]) return false;
      for (int k = 0; k < fz; ++k) {
        if (space_.CellAt(i, j, k) != CellState::kUnknown) return false;
      }
    }
  }
  return true;
}

bool ReferencePacker::TryPlace(int type, Placement* placement) {
  const std::array<int, 3>& tc = templates_[static_cast<size_t>(type)];
  bool found = false;
  Placement best;
  const int orientations = tc[0] == tc[1] ? 1 : 2;
  for (int o = 0; o < orientations; ++o) {
    const int fx = o == 0 ? tc[0] : tc[1];
    const int fy = o == 0 ? tc[1] : tc[0];
    if (fx > cells_[0] || fy > cells_[1] || tc[2] > cells_[2]) continue;
    // Scan order is the rule's preference order, so the first fit is this orientation's best.
    bool placed = false;
    for (int j0 = cells_[1] - fy; j0 >= 0 && !placed; --j0) {
      for (int i0 = 0; i0 + fx <= cells_[0] && !placed; ++i0) {
        if (!Fits(i0, j0, fx, fy, tc[2])) continue;
        placed = true;
        const int back = j0 + fy;
        const int best_back = best.j + best.fy;
        if (!found || back > best_back || (back == best_back && i0 < best.i)) {
          best = Placement{type, i0, j0, fx, fy, tc[2], o == 1};
          found = true;
        }
      }
    }
  }
  if (!found) return false;
  for (int j = best.j; j < best.j + best.fy; ++j) {
    for (int i = best.i; i < best.i + best.fx; ++i) taken_[static_cast<size_t>(j) * cells_[0] + i] = true;
  }
  *placement = best;
  return true;
}

}  // namespace rummage
