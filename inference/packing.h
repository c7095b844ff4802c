// Greedy packing of object templates into a container's unobserved space (paper Sec. III-B, Fig. 3).
//
// Placement rule, as people fill shelves: every object rests on the floor (no stacking) and is pushed as far
// back as it goes, then as far left; of its two yaw orientations (as listed, and turned 90 degrees) the one whose
// back face ends deeper wins, ties go to the leftmost, then to the unturned orientation. A placement may only use
// cells that are unknown from the floor up to the object's height and not taken by an object packed earlier in
// the same configuration; known-free, occupied and wall cells are never used. Templates are the catalog's
// bounding boxes rounded up to whole cells.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/box.h"
#include "inference/occupancy_grid.h"

namespace rummage {

// Template size in cells (x, y, z) for a bounding size in metres: rounded up to whole cells.
std::array<int, 3> TemplateCells(const std::array<double, 3>& size, double resolution);

struct Placement {
  int type = -1;
  int i = 0, j = 0;     // cell of the left-front-bottom corner
  int fx = 0, fy = 0;   // footprint in cells after orientation
  int fz = 0;           // height in cells
  bool rotated = false; // turned 90 degrees about z
  Box3 ToBox(double resolution) const;
};

// Everything the inner loop needs, precomputed once per map change: per template, orientation and row of cells,
// a bit mask over x of the columns where an object could start, i.e. where the next fx columns all have unknown
// clearance from the floor of at least the template's height ("run starts").
class PackingSpace {
 public:
  static constexpr int kMaxWords = 8;  // 512 cells across

  // template_sizes[t]: bounding size in metres of type t (the index used by TryPlace).
  PackingSpace(const OccupancyGrid& grid, const std::vector<std::array<double, 3>>& template_sizes);

  int num_templates() const { return static_cast<int>(templates_.size()); }
  const std::array<int, 3>& template_cells(int t) const { return templates_[static_cast<size_t>(t)]; }
  const std::array<int, 3>& cells() const { return cells_; }
  double resolution() const { return resolution_; }
  int words() const { return words_; }
  // Footprint (fx, fy) of template t in orientation o (0 as listed, 1 turned); o = 1 only if it differs.
  int orientations(int t) const { return template_cells(t)[0] == template_cells(t)[1] ? 1 : 2; }
  // Columns of row j where template t's height fits.
  const uint64_t* fit_row(int t, int j) const {
    return fit_rows_.data() + (static_cast<size_t>(t) * cells_[1] + static_cast<size_t>(j)) * words_;
  }
  // Run starts of row j for template t in orientation o with nothing packed yet.
  const uint64_t* initial_starts(int t, int o, int j) const {
    return initial_starts_.data() + StartsIndex(t, o, j) * words_;
  }
  size_t StartsIndex(int t, int o, int j) const {
    return (static_cast<size_t>(t) * 2 + static_cast<size_t>(o)) * cells_[1] + static_cast<size_t>(j);
  }
  bool fits_empty(int t) const { return fits_empty_[static_cast<size_t>(t)] != 0; }
  // Whether any cell is unknown at all (whether anything, however small, could still be hidden).
  bool has_unknown() const { return has_unknown_; }
  // Unknown clearance of column (i, j) in cells, for tests and reference packers.
  int clearance(int i, int j) const { return clearance_[static_cast<size_t>(j) * cells_[0] + i]; }

 private:
  std::array<int, 3> cells_;
  double resolution_;
  int words_;
  std::vector<std::array<int, 3>> templates_;
  std::vector<int> clearance_;
  std::vector<uint64_t> fit_rows_;
  std::vector<uint64_t> initial_starts_;
  std::vector<uint8_t> fits_empty_;  // whether a template fits with nothing else packed
  bool has_unknown_ = false;
};

// One packing configuration in progress: the columns taken so far. Rows that no object touched since Reset use
// the space's precomputed run starts; touched rows are recomputed once per template and cached until touched again.
class Packer {
 public:
  explicit Packer(const PackingSpace& space);
  void Reset();
  // Places one object of template type by the rule above; returns false (and changes nothing) if it does not fit.
  bool TryPlace(int type, Placement* placement);

 private:
  bool FindBest(int type, Placement* best);
  const uint64_t* Starts(int type, int o, int fx, int j);
  void Take(const Placement& p);

  const PackingSpace& space_;
  std::vector<uint64_t> used_;  // rows x words
  uint64_t stamp_ = 1;          // increases on every Reset and Take
  uint64_t reset_stamp_ = 1;
  std::vector<uint64_t> row_stamp_;     // when each row was last taken from
  std::vector<uint64_t> cache_;         // run starts of touched rows, indexed like the space's initial starts
  std::vector<uint64_t> cache_stamp_;   // when each cached entry was computed
};

}  // namespace rummage
