// Object assets (env/mujoco/object_library.h), checked against the catalog's cup.
#include "core/error.h"
#include "env/mujoco/object_library.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const rummage::Catalog catalog = rummage::Catalog::Load(RUMMAGE_SOURCE_DIR "/models/objects/catalog.json");
  const std::string file = rummage::fuzz::WriteScratch("asset.xml", rummage::fuzz::Text(data, size));
  try {
    rummage::LoadObjectAsset(file, catalog.type(*catalog.Find("cup")));
  } catch (const rummage::InputError&) {
  }
  return 0;
}
