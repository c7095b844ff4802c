#include "env/mujoco/frame_panels.h"

#include <algorithm>
#include <cmath>

namespace rummage {

RgbImage FramePanels(const Frame& frame, const mjModel* model) {
  const int w = frame.width, h = frame.height;
  RgbImage image{3 * w, h, std::vector<uint8_t>(static_cast<size_t>(9 * w * h), 0)};
  // Something was hit where the segmentation names a geom (the skybox is drawn at a finite depth, so the depth
  // alone cannot tell).
  const auto hit = [&](size_t p) { return frame.segmentation.empty() ? frame.depth[p] < 0.99f * static_cast<float>(
                                                                           model->vis.map.zfar * model->stat.extent)
                                                                     : frame.segmentation[p] >= 0; };
  float near = 1e9f;
  for (size_t p = 0; p < frame.depth.size(); ++p) {
    if (hit(p)) near = std::min(near, frame.depth[p]);
  }
  const float range = 1.0f;  // metres shown, from the nearest hit: a cupboard's depth then spans a third of it
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y * w + x);
      uint8_t* out = image.rgb.data() + 3 * static_cast<size_t>(y * 3 * w + x);
      std::copy_n(frame.rgb.data() + 3 * p, 3, out);
      uint8_t* depth = out + 3 * static_cast<size_t>(w);
      if (!hit(p)) {
        depth[2] = 60;
      } else {
        const float t = std::clamp((frame.depth[p] - near) / range, 0.0f, 1.0f);
        std::fill_n(depth, 3, static_cast<uint8_t>(255.0f - 215.0f * t));
      }
      uint8_t* segment = out + 6 * static_cast<size_t>(w);
      const int geom = frame.segmentation.empty() ? -1 : frame.segmentation[p];
      if (geom >= 0) {
        // A fixed, well-spread colour per body (golden-ratio hues would need HSV; a multiplicative hash will do).
        const uint32_t hash = static_cast<uint32_t>(model->geom_bodyid[geom] + 1) * 2654435761u;
        segment[0] = static_cast<uint8_t>(64 + (hash >> 24) % 192);
        segment[1] = static_cast<uint8_t>(64 + (hash >> 16) % 192);
        segment[2] = static_cast<uint8_t>(64 + (hash >> 8) % 192);
      }
    }
  }
  return image;
}

}  // namespace rummage
