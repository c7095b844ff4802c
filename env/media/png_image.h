// PNG images of rendered frames, encoded in process with FFmpeg's PNG encoder (libavcodec), so a headless machine
// can show what the robot saw without an X server or the ffmpeg program.
#pragma once

#include <string>

#include "env/media/rgb_image.h"

namespace rummage {

// PNG file bytes; throws std::runtime_error (with FFmpeg's reason) if the image's pixels do not match its size or
// the encoder fails.
std::string EncodePng(const RgbImage& image);

}  // namespace rummage
