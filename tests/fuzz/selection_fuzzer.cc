// Trial lists (bench run --video, --trials: benchmark/runner/trial_selection.h) and shard specs (--shard K/N,
// benchmark/runner/shards.h). The first byte picks which, and the suite's trial count for a trial list.
#include "benchmark/runner/shards.h"
#include "benchmark/runner/trial_selection.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = rummage::fuzz::Text(data + 1, size - 1);
  try {
    if (data[0] & 1) {
      const rummage::ShardSpec spec = rummage::ShardSpec::Parse(text, "--shard");
      for (size_t trial = 0; trial < 64; ++trial) (void)spec.Holds(trial, 1 + data[0] % 7);
    } else {
      const size_t trials = 1 + (static_cast<size_t>(data[0]) << 4);
      const rummage::TrialSelection selection = rummage::TrialSelection::Parse(text, trials, "--video");
      for (size_t trial = 0; trial < trials; trial += 1 + trials / 64) (void)selection.Contains(trial);
    }
  } catch (const rummage::InputError&) {
  }
  return 0;
}
