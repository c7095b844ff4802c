// A strip of an episode's frames side by side (the README's): frames kept at half the video's size as the
// episode goes, then some of them picked and laid out left to right, 4 pixels apart on white.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "env/media/rgb_image.h"

namespace rummage {

class StripBuilder {
 public:
  // Keeps a half-size copy (a 2 x 2 box filter) of a frame: RGB24, width x height, bottom row first (OpenGL's
  // order); the copy is top row first, as images are.
  void Keep(const std::vector<uint8_t>& pixels, int width, int height);
  size_t size() const { return kept_.size(); }
  // Up to n kept frames, evenly picked (the first and the last included).
  RgbImage Strip(int n) const;
  // The kept frames `picks` (indices in the order they were kept); indices past the last are left out.
  RgbImage Strip(const std::vector<size_t>& picks) const;

 private:
  std::vector<RgbImage> kept_;
};

}  // namespace rummage
