// An RGB picture in memory: what the media encoders take and the MuJoCo world's frame panels make.
#pragma once

#include <cstdint>
#include <vector>

namespace rummage {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, top row first
};

}  // namespace rummage
