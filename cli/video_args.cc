#include "cli/video_args.h"

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace rummage::cli {

void VideoArgs::AddTo(CLI::App* cmd, CLI::Option* needs) {
  const std::vector<CLI::Option*> flags = {
      cmd->add_option("--video-width", options.video.width, "Video frame width (even)"),
      cmd->add_option("--video-height", options.video.height, "Video frame height (even)"),
      cmd->add_option("--video-fps", options.video.fps, "Frames per second of episode time"),
      cmd->add_option("--video-crf", options.video.crf, "Quality: 0 (lossless) to 51 (worst)"),
      cmd->add_option("--video-codec", options.video.codec, "auto (H.264, else MPEG-4), h264 or mpeg4"),
      cmd->add_option("--video-camera", cameras, "head, overview, or both side by side"),
      cmd->add_option("--video-look-hold", options.look_hold_s, "Seconds each look is shown")};
  for (CLI::Option* flag : flags) {
    flag->capture_default_str();
    if (needs != nullptr) flag->needs(needs);
  }
}

RecorderOptions VideoArgs::Options() const {
  RecorderOptions out = options;
  if (!ParseRecorderCameras(cameras, &out.cameras)) {
    throw InputError("--video-camera", "", "must be head, overview or both (not '" + cameras + "')");
  }
  if (const std::optional<OptionProblem> problem = out.Problem()) {
    // The flag is --video- and the field's name, as the flags above are named (look_hold_s: --video-look-hold).
    std::string flag = problem->key == "look_hold_s" ? "look-hold" : problem->key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw InputError("--video-" + flag, "", problem->message);
  }
  return out;
}

}  // namespace rummage::cli
