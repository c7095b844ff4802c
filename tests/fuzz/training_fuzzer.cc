// Training-container files (inference/prior_fit.h) and the prior fitted to them.
#include "core/json_io.h"
#include "inference/prior_fit.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto containers = rummage::TrainingContainersFromJson(
        rummage::ParseJsonText(rummage::fuzz::Text(data, size), "training.json"), "training.json");
    rummage::FitPrior({"cup", "glass", "bowl", "can"}, containers, rummage::PriorFitOptions{}, "training.json");
  } catch (const rummage::InputError&) {
  }
  return 0;
}
