// The video flags `bench run --video` and `episode` share, checked by RecorderOptions::Problem (the one place their
// bounds are written), with errors naming the flag.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "benchmark/video/episode_recorder.h"

namespace rummage::cli {

struct VideoArgs {
  RecorderOptions options;
  std::string cameras = "both";

  // needs (may be null): the option the video flags go with (bench run's --video); they are refused without it.
  void AddTo(CLI::App* cmd, CLI::Option* needs = nullptr);
  RecorderOptions Options() const;  // throws InputError("--video-<flag>", ...)
};

}  // namespace rummage::cli
