// Catalog files (inference/catalog.h).
#include "core/json_io.h"
#include "inference/catalog.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    rummage::Catalog::FromJson(rummage::ParseJsonText(rummage::fuzz::Text(data, size), "catalog.json"), "catalog.json");
  } catch (const rummage::InputError&) {
  }
  return 0;
}
