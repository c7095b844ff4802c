// One line of trials.jsonl as resume and the report read it (benchmark/runner/trial_record.h); an accepted record
// must write back to itself.
#include "benchmark/runner/trial_record.h"
#include "core/json_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const nlohmann::json json = rummage::ParseJsonText(rummage::fuzz::Text(data, size), "trials.jsonl");
    const rummage::TrialRecord record = rummage::TrialRecord::FromJson(json, "trials.jsonl", "line 1");
    const rummage::TrialRecord again = rummage::TrialRecord::FromJson(record.ToJson(), "again", "line 1");
    if (again.ToJson() != record.ToJson()) __builtin_trap();
  } catch (const rummage::InputError&) {
  }
  return 0;
}
