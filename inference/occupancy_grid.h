// Dense snapshot of a container's unobserved-space map: one state per cell, the packer's input.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace rummage {

enum class CellState : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

class OccupancyGrid {
 public:
  OccupancyGrid(std::array<int, 3> cells, double resolution)
      : cells_(cells), resolution_(resolution),
        states_(static_cast<size_t>(cells[0]) * cells[1] * cells[2], CellState::kUnknown) {}

  const std::array<int, 3>& cells() const { return cells_; }
  double resolution() const { return resolution_; }
  CellState at(int i, int j, int k) const { return states_[Index(i, j, k)]; }
  void set(int i, int j, int k, CellState state) { states_[Index(i, j, k)] = state; }
  size_t CountUnknown() const {
    return static_cast<size_t>(std::count(states_.begin(), states_.end(), CellState::kUnknown));
  }

 private:
  size_t Index(int i, int j, int k) const {
    return static_cast<size_t>(i) + static_cast<size_t>(cells_[0]) * (static_cast<size_t>(j) + static_cast<size_t>(cells_[1]) * k);
  }

  std::array<int, 3> cells_;
  double resolution_;
  std::vector<CellState> states_;
};

}  // namespace rummage
