// The PR2 demonstration file (rummage demo pr2 --demo, benchmark/demos/pr2_search.h), read and checked up to the
// world, and its "mujoco" block read as the world reads it. Written where the shipped demo's relative paths
// resolve: a scratch demos/pr2-search/ holding links to the shipped demo's catalog, training and domain, beside a
// link to the robots.
#include <filesystem>

#include "benchmark/demos/pr2_search.h"
#include "env/mujoco/mujoco_world_options.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = [] {
    namespace fs = std::filesystem;
    const std::string scratch = rummage::fuzz::ScratchDir();
    fs::create_directories(scratch + "/demos/pr2-search");
    std::error_code ec;
    for (const char* file : {"catalog.json", "training.json", "domain.json", "mjcf"}) {
      fs::create_symlink(RUMMAGE_SOURCE_DIR "/models/demos/pr2-search/" + std::string(file),
                         scratch + "/demos/pr2-search/" + file, ec);
    }
    fs::create_directory_symlink(RUMMAGE_SOURCE_DIR "/models/robots", scratch + "/robots", ec);
    return true;
  }();
  (void)ready;
  const std::string path = rummage::fuzz::WriteScratch("demos/pr2-search/demo.json", rummage::fuzz::Text(data, size));
  try {
    const rummage::Pr2SearchSetup setup = rummage::ReadPr2Search(path);
    rummage::MujocoWorldOptions options;
    rummage::MujocoWorldOptions::Fields().Read(rummage::JsonField(setup.mujoco, path, "mujoco"), &options);
    (void)options.Problem();
  } catch (const rummage::InputError&) {
  }
  return 0;
}
