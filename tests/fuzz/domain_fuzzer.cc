// Domain files (env/domain.h), against the shipped catalog.
#include "core/json_io.h"
#include "env/domain.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const rummage::Catalog catalog = rummage::Catalog::Load(RUMMAGE_SOURCE_DIR "/models/objects/catalog.json");
  try {
    rummage::Domain::FromJson(rummage::ParseJsonText(rummage::fuzz::Text(data, size), "domain.json"), catalog,
                              "domain.json");
  } catch (const rummage::InputError&) {
  }
  return 0;
}
