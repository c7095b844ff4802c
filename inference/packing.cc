#include "inference/packing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rummage {
namespace {

// s &= s >> k over a little-endian multi-word bit row (bit i of the row = column i).
inline void AndShiftedRight(uint64_t* s, int words, int k) {
  const int word_shift = k / 64;
  const int bit_shift = k % 64;
  const int full = words - word_shift;  // words that receive bits from inside the row
  if (bit_shift == 0) {
    for (int w = 0; w < full; ++w) s[w] &= s[w + word_shift];
  } else {
    for (int w = 0; w + 1 < full; ++w) {
      s[w] &= (s[w + word_shift] >> bit_shift) | (s[w + word_shift + 1] << (64 - bit_shift));
    }
    if (full > 0) s[full - 1] &= s[words - 1] >> bit_shift;
  }
  for (int w = std::max(full, 0); w < words; ++w) s[w] = 0;
}

// After this, bit i of s is set iff columns i .. i+run-1 were all set.
inline void KeepRunStarts(uint64_t* s, int words, int run) {
  int length = 1;
  while (2 * length <= run) {
    AndShiftedRight(s, words, length);
    length *= 2;
  }
  if (length < run) AndShiftedRight(s, words, run - length);
}

inline int LowestSetBit(const uint64_t* s, int words) {
  for (int w = 0; w < words; ++w) {
    if (s[w] != 0) return w * 64 + __builtin_ctzll(s[w]);
  }
  return -1;
}

}  // namespace

std::array<int, 3> TemplateCells(const std::array<double, 3>& size, double resolution) {
  std::array<int, 3> cells{};
  for (int k = 0; k < 3; ++k) cells[k] = std::max(1, static_cast<int>(std::ceil(size[k] / resolution - 1e-6)));
  return cells;
}

Box3 Placement::ToBox(double resolution) const {
  return Box3{{i * resolution, j * resolution, 0.0}, {(i + fx) * resolution, (j + fy) * resolution, fz * resolution}};
}

PackingSpace::PackingSpace(const OccupancyGrid& grid, const std::vector<std::array<double, 3>>& template_sizes)
    : cells_(grid.cells()), resolution_(grid.resolution()), words_((grid.cells()[0] + 63) / 64) {
  if (words_ > kMaxWords) throw std::invalid_argument("PackingSpace: container wider than 512 cells");
  const int nx = cells_[0], ny = cells_[1], nz = cells_[2];
  clearance_.assign(static_cast<size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      int k = 0;
      while (k < nz && grid.at(i, j, k) == CellState::kUnknown) ++k;
      clearance_[static_cast<size_t>(j) * nx + i] = k;
      has_unknown_ |= k > 0;
    }
  }
  for (const auto& size : template_sizes) templates_.push_back(TemplateCells(size, resolution_));
  fit_rows_.assign(templates_.size() * ny * words_, 0);
  fits_empty_.assign(templates_.size(), 0);
  for (size_t t = 0; t < templates_.size(); ++t) {
    for (int j = 0; j < ny; ++j) {
      uint64_t* row = fit_rows_.data() + (t * ny + j) * words_;
      for (int i = 0; i < nx; ++i) {
        if (clearance_[static_cast<size_t>(j) * nx + i] >= templates_[t][2]) row[i / 64] |= uint64_t{1} << (i % 64);
      }
    }
  }
  initial_starts_.assign(templates_.size() * 2 * ny * words_, 0);
  for (size_t t = 0; t < templates_.size(); ++t) {
    const int ti = static_cast<int>(t);
    for (int o = 0; o < orientations(ti); ++o) {
      const int fx = o == 0 ? templates_[t][0] : templates_[t][1];
      for (int j = 0; j < ny; ++j) {
        uint64_t* starts = initial_starts_.data() + StartsIndex(ti, o, j) * words_;
        std::copy(fit_row(ti, j), fit_row(ti, j) + words_, starts);
        KeepRunStarts(starts, words_, fx);
      }
    }
  }
  for (size_t t = 0; t < templates_.size(); ++t) {
    Packer packer(*this);
    fits_empty_[t] = 1;  // let FindBest run
    Placement p;
    fits_empty_[t] = packer.TryPlace(static_cast<int>(t), &p) ? 1 : 0;
  }
}

Packer::Packer(const PackingSpace& space)
    : space_(space),
      used_(static_cast<size_t>(space.cells()[1]) * space.words(), 0),
      row_stamp_(static_cast<size_t>(space.cells()[1]), 0),
      cache_(static_cast<size_t>(space.num_templates()) * 2 * space.cells()[1] * space.words(), 0),
      cache_stamp_(static_cast<size_t>(space.num_templates()) * 2 * space.cells()[1], 0) {}

void Packer::Reset() {
  std::fill(used_.begin(), used_.end(), 0);
  reset_stamp_ = ++stamp_;
}

const uint64_t* Packer::Starts(int type, int o, int fx, int j) {
  if (row_stamp_[static_cast<size_t>(j)] <= reset_stamp_) return space_.initial_starts(type, o, j);
  const size_t index = space_.StartsIndex(type, o, j);
  const int words = space_.words();
  uint64_t* starts = cache_.data() + index * words;
  if (cache_stamp_[index] < row_stamp_[static_cast<size_t>(j)]) {
    const uint64_t* fit = space_.fit_row(type, j);
    const uint64_t* taken = used_.data() + static_cast<size_t>(j) * words;
    for (int w = 0; w < words; ++w) starts[w] = fit[w] & ~taken[w];
    KeepRunStarts(starts, words, fx);
    cache_stamp_[index] = stamp_;
  }
  return starts;
}

bool Packer::FindBest(int type, Placement* best) {
  const std::array<int, 3>& tc = space_.template_cells(type);
  const int nx = space_.cells()[0], ny = space_.cells()[1], nz = space_.cells()[2];
  const int words = space_.words();
  bool found = false;
  int best_back = -1;
  for (int o = 0; o < space_.orientations(type); ++o) {
    const int fx = o == 0 ? tc[0] : tc[1];
    const int fy = o == 0 ? tc[1] : tc[0];
    if (fx > nx || fy > ny || tc[2] > nz) continue;
    // A window of fy rows can hold the object at column i iff i is a run start in every row of the window (run
    // starts distribute over AND). Rows are ANDed from the window's back row forward; a row with no run start at
    // all rules out every window through it.
    int j0 = ny - fy;
    while (j0 >= 0) {
      const int back = j0 + fy;
      if (found && back < best_back) break;  // cannot beat the placement already found
      uint64_t window[PackingSpace::kMaxWords];
      for (int w = 0; w < words; ++w) window[w] = ~uint64_t{0};
      int dead_row = -1;
      uint64_t any = 0;
      for (int j = back - 1; j >= j0; --j) {
        const uint64_t* starts = Starts(type, o, fx, j);
        uint64_t row_any = 0;
        any = 0;
        for (int w = 0; w < words; ++w) {
          row_any |= starts[w];
          any |= window[w] &= starts[w];
        }
        if (row_any == 0) {
          dead_row = j;
          break;
        }
        if (any == 0) break;
      }
      if (dead_row >= 0) {
        j0 = dead_row - fy;
        continue;
      }
      if (any != 0) {
        const int i = LowestSetBit(window, words);
        // Deeper back face wins; then leftmost; then the unturned orientation (tried first).
        if (!found || back > best_back || (back == best_back && i < best->i)) {
          *best = Placement{type, i, j0, fx, fy, tc[2], o == 1};
          best_back = back;
          found = true;
        }
        break;
      }
      --j0;
    }
  }
  return found;
}

void Packer::Take(const Placement& p) {
  const int words = space_.words();
  // The footprint's columns as a multi-word mask, ORed into each of its rows.
  uint64_t mask[PackingSpace::kMaxWords] = {};
  for (int w = 0; w < words; ++w) {
    const int lo = std::max(p.i - 64 * w, 0), hi = std::min(p.i + p.fx - 64 * w, 64);
    if (lo >= hi) continue;
    const uint64_t upto_hi = hi == 64 ? ~uint64_t{0} : (uint64_t{1} << hi) - 1;
    mask[w] = upto_hi & ~((uint64_t{1} << lo) - 1);
  }
  ++stamp_;
  for (int j = p.j; j < p.j + p.fy; ++j) {
    row_stamp_[static_cast<size_t>(j)] = stamp_;
    uint64_t* row = used_.data() + static_cast<size_t>(j) * words;
    for (int w = 0; w < words; ++w) row[w] |= mask[w];
  }
}

bool Packer::TryPlace(int type, Placement* placement) {
  if (!space_.fits_empty(type)) return false;
  Placement best;
  if (!FindBest(type, &best)) return false;
  Take(best);
  *placement = best;
  return true;
}

}  // namespace rummage
