// A URDF and its side file (env/mujoco/urdf_to_mjcf.h): the input is the URDF, then a NUL byte, then the side
// file; without a NUL, the shipped PR2 side file is used.
#include <cstring>

#include "core/error.h"
#include "env/mujoco/urdf_to_mjcf.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = rummage::fuzz::Text(data, size);
  const size_t split = text.find('\0');
  const std::string urdf = rummage::fuzz::WriteScratch("robot.urdf", text.substr(0, split));
  const std::string extras = split == std::string::npos
                                 ? std::string(RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2_mjcf.json")
                                 : rummage::fuzz::WriteScratch("extras.json", text.substr(split + 1));
  try {
    rummage::UrdfToMjcf(urdf, extras);
  } catch (const rummage::InputError&) {
  }
  return 0;
}
