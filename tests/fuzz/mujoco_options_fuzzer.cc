// A suite's "mujoco" block (env/mujoco/mujoco_world_options.h): every option as the world reads it, its problem,
// and the scene's layout for a four-cupboard domain (the ring among them), with no scene compiled. Written where a
// suite's ../../models/robots/... paths resolve (a scratch a/b/ beside a link to models/).
#include <filesystem>

#include "core/json_io.h"
#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/scene_mjcf.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const rummage::Domain domain = [] {
    std::filesystem::create_directories(rummage::fuzz::ScratchDir() + "/a/b");
    std::error_code ec;
    std::filesystem::create_directory_symlink(RUMMAGE_SOURCE_DIR "/models", rummage::fuzz::ScratchDir() + "/models", ec);
    rummage::Domain d;
    for (int c = 0; c < 4; ++c) d.containers.push_back({"c" + std::to_string(c), {0.4, 0.3, 0.3}, 0.02});
    d.objects.push_back({0, 0, rummage::Box3{{0.0, 0.0, 0.0}, {0.08, 0.08, 0.1}}});
    d.target_type = 0;
    return d;
  }();
  const std::string path = rummage::fuzz::ScratchDir() + "/a/b/suite.json";
  try {
    const nlohmann::json block = rummage::ParseJsonText(rummage::fuzz::Text(data, size), path);
    rummage::MujocoWorldOptions options;
    rummage::MujocoWorldOptions::Fields().Read(rummage::JsonField(block, path, "mujoco"), &options);
    if (!options.Problem()) rummage::LayoutScene(domain, options.Layout());
  } catch (const rummage::InputError&) {
  }
  return 0;
}
