// Container files (inference/container.h).
#include "core/json_io.h"
#include "inference/container.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    rummage::ContainerDescription::FromJson(
        rummage::ParseJsonText(rummage::fuzz::Text(data, size), "container.json"), "container.json");
  } catch (const rummage::InputError&) {
  }
  return 0;
}
