#include "benchmark/video/strip_builder.h"

#include <algorithm>
#include <cmath>

namespace rummage {

void StripBuilder::Keep(const std::vector<uint8_t>& pixels, int width, int height) {
  const int w = width / 2, h = height / 2, stride = 3 * width;
  RgbImage small{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h))};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        const size_t src = static_cast<size_t>((2 * y) * stride + 6 * x + ch);
        const int sum = pixels[src] + pixels[src + 3] + pixels[src + static_cast<size_t>(stride)] +
                        pixels[src + static_cast<size_t>(stride) + 3];
        small.rgb[static_cast<size_t>(3 * ((h - 1 - y) * w + x) + ch)] = static_cast<uint8_t>(sum / 4);
      }
    }
  }
  kept_.push_back(std::move(small));
}

RgbImage StripBuilder::Strip(int n) const {
  if (kept_.empty() || n <= 0) return {};
  const int count = std::min<int>(n, static_cast<int>(kept_.size()));
  std::vector<size_t> picks;
  for (int k = 0; k < count; ++k) {
    picks.push_back(count == 1 ? kept_.size() - 1
                               : static_cast<size_t>(std::lround(static_cast<double>(k) * (kept_.size() - 1) / (count - 1))));
  }
  return Strip(picks);
}

RgbImage StripBuilder::Strip(const std::vector<size_t>& picks) const {
  std::vector<const RgbImage*> frames;
  for (size_t pick : picks) {
    if (pick < kept_.size()) frames.push_back(&kept_[pick]);
  }
  RgbImage strip;
  if (frames.empty()) return strip;
  const int count = static_cast<int>(frames.size());
  const int w = kept_.front().width, h = kept_.front().height, gap = 4;
  strip.width = count * w + (count - 1) * gap;
  strip.height = h;
  strip.rgb.assign(static_cast<size_t>(3 * strip.width * h), 255);
  for (int k = 0; k < count; ++k) {
    const RgbImage& frame = *frames[static_cast<size_t>(k)];
    for (int y = 0; y < h; ++y) {
      std::copy_n(frame.rgb.data() + static_cast<size_t>(3 * y * w), static_cast<size_t>(3 * w),
                  strip.rgb.data() + static_cast<size_t>(3 * (y * strip.width + k * (w + gap))));
    }
  }
  return strip;
}

}  // namespace rummage
