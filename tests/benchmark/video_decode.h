// Decodes an MP4 file through libavformat/libavcodec, independently of the writer, for tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rummage::testing {

struct DecodedVideo {
  std::string codec;   // libavcodec's name: "h264", "mpeg4"
  int width = 0, height = 0;
  double fps = 0.0;    // the stream's average frame rate
  double duration_s = 0.0;  // the stream's duration
  std::vector<uint64_t> frame_hashes;  // of each decoded frame's luma plane, in order
};

// Throws std::runtime_error with FFmpeg's reason if the file does not open or decode.
DecodedVideo DecodeVideo(const std::string& path);

}  // namespace rummage::testing
