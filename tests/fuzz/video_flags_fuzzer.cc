// The video flags (--video-width, --video-height, --video-fps, --video-crf, --video-codec, --video-camera,
// --video-look-hold: cli/video_args.h) as the command line passes them: the input's NUL-separated words are the
// arguments of a command that takes them.
#include <CLI/CLI.hpp>

#include <vector>

#include "cli/video_args.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> words;
  std::string word;
  for (size_t i = 0; i < size && words.size() < 64; ++i) {
    if (data[i] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word += static_cast<char>(data[i]);
    }
  }
  if (!word.empty()) words.push_back(word);
  CLI::App app{"video flags"};
  rummage::cli::VideoArgs video;
  video.AddTo(&app);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
    (void)video.Options();
  } catch (const CLI::ParseError&) {
  } catch (const rummage::InputError&) {
  }
  return 0;
}
