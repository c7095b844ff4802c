// MP4 videos of rendered frames through FFmpeg's libraries (libavcodec, libavformat, libswscale): H.264 (libx264)
// in yuv420p, or MPEG-4 Part 2 where libavcodec has no H.264 encoder. Frames are converted and encoded as they
// arrive, never kept, so memory stays constant however long the video. The file is written under a temporary name
// beside the final one (".<name>.partial") and renamed only by Finish(): a failed, abandoned or killed recording
// never leaves a file under the final name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/options.h"

namespace rummage {

struct VideoOptions {
  int width = 640, height = 480;  // even (yuv420p halves the colour planes), in [16, 3840] x [16, 2160]
  int fps = 30;                   // frames per second of video, in [1, 240]
  int crf = 23;                   // H.264 quality, 0 (lossless) to 51 (worst); MPEG-4 maps it onto its q scale
  // "auto": H.264, or MPEG-4 with a one-line notice if libavcodec has no H.264 encoder; "h264" or "mpeg4" force one.
  std::string codec = "auto";
  std::string preset = "veryfast";  // libx264's speed/size trade-off (ultrafast ... veryslow)
  // field (optional) gets the offending option's name.
  std::optional<OptionProblem> Problem() const;  // the first bad field, by its name here
};

class VideoWriter {
 public:
  // Opens the encoder and the temporary file beside path. Throws InputError(path, field, ...) for invalid options,
  // an unwritable folder or a codec FFmpeg lacks.
  VideoWriter(std::string path, const VideoOptions& options);
  ~VideoWriter();  // without Finish(): the temporary file is removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame of width x height RGB24 pixels; stride is the bytes from one row to the next, and bottom_up says the
  // first row in memory is the picture's bottom row (as OpenGL reads pixels).
  void AddFrame(const uint8_t* rgb, int stride, bool bottom_up);
  // Flushes the encoder, writes the trailer and renames the file to its final name. A later call does nothing.
  void Finish();
  // Finish() to another final name (e.g. one that says how the episode ended).
  void FinishAs(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_; }
  const std::string& codec() const { return codec_; }  // "h264" or "mpeg4"
  int64_t frames() const { return frames_; }

 private:
  struct Ffmpeg;
  void Drain(bool flush);
  void Close();

  std::string path_, temporary_, codec_;
  VideoOptions options_;
  int64_t frames_ = 0;
  bool finished_ = false;
  std::unique_ptr<Ffmpeg> ff_;
};

// The temporary name VideoWriter writes under for final name path.
std::string PartialVideoPath(const std::string& path);

}  // namespace rummage
