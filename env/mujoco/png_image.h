// PNG images of rendered frames, encoded in process with FFmpeg's PNG encoder (libavcodec), so a headless machine
// can show what the robot saw without an X server or the ffmpeg program.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "env/mujoco/offscreen_renderer.h"

namespace rummage {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, top row first
};

// PNG file bytes; throws std::runtime_error (with FFmpeg's reason) if the image's pixels do not match its size or
// the encoder fails.
std::string EncodePng(const RgbImage& image);

// A frame's three layers side by side: colour; depth (white at the nearest hit, darkening linearly to near-black 1 m
// further and beyond, nothing hit dark blue); segmentation (one colour per body, background black).
RgbImage FramePanels(const Frame& frame, const mjModel* model);

}  // namespace rummage
