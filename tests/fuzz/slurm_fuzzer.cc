// bench slurm's options (benchmark/runner/slurm.h): the input's lines are the partition, the time limit, the job
// name and the numbers (shards, cpus, gpus, max running); options without a problem become a job script.
#include <sstream>

#include "benchmark/runner/slurm.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream lines(rummage::fuzz::Text(data, size));
  rummage::SlurmOptions options;
  std::string job, numbers;
  std::getline(lines, options.partition);
  std::getline(lines, options.time);
  std::getline(lines, job);
  std::getline(lines, numbers);
  std::istringstream n(numbers);
  n >> options.shards >> options.cpus_per_task >> options.gpus_per_task >> options.max_running;
  if (options.Problem()) return 0;
  std::vector<int> shards;
  for (int k = 0; k < options.shards && k < 4096; k += 1 + k % 3) shards.push_back(k);
  (void)rummage::SlurmScript("/usr/bin/rummage", "/suites/s.json", "/results", job, options, shards);
  return 0;
}
