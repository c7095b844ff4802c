// Suite files (benchmark/runner/suite.h), with the built-in policies and both worlds. The suite is written where
// the shipped suites' relative catalog and robot paths resolve (a scratch a/b/ beside a link to models/).
#include <filesystem>

#include "benchmark/runner/suite.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/shelf_sim/shelf_world.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto setup = [] {
    std::filesystem::create_directories(rummage::fuzz::ScratchDir() + "/a/b");
    std::error_code ec;
    std::filesystem::create_directory_symlink(RUMMAGE_SOURCE_DIR "/models", rummage::fuzz::ScratchDir() + "/models", ec);
    struct Registries {
      rummage::PolicyRegistry policies;
      rummage::WorldRegistry worlds;
    };
    auto r = std::make_unique<Registries>();
    rummage::RegisterBuiltinPolicies(r->policies);
    rummage::RegisterShelfWorld(r->worlds);
    rummage::RegisterMujocoWorld(r->worlds);
    return r;
  }();
  const std::string path = rummage::fuzz::WriteScratch("a/b/suite.json", rummage::fuzz::Text(data, size));
  try {
    rummage::LoadSuite(path, setup->policies, setup->worlds);
  } catch (const rummage::InputError&) {
  }
  return 0;
}
