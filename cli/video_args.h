// The video flags `bench run --video` and `episode` share, checked by RecorderOptions::IsValid (the one place their
// bounds are written), with errors naming the flag.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "benchmark/video/episode_recorder.h"

namespace rummage::cli {

struct VideoArgs {
  RecorderOptions options;
  std::string cameras = "both";

  void AddTo(CLI::App* cmd);
  RecorderOptions Options() const;  // throws InputError("--video-<flag>", ...)
};

}  // namespace rummage::cli
