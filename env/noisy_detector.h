// A noisy object detector, shared by the worlds that offer one (the shelf world's and the MuJoCo world's "miss_rate"
// and "confusion_rate"; both 0: perfect recognition, as in the paper). Each look misses an object in view that is not
// yet seen with probability miss_rate, and an object's first detection reports a wrong type, drawn uniformly from the
// others, with probability confusion_rate, a mistake it keeps. Draws come in the order looks ask for them (the shelf
// world's objects as its lines of sight meet them from the left, the MuJoCo world's in id order), from a generator the world seeds at Reset, so a trial is deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.h"

namespace rummage {

class NoisyDetector {
 public:
  NoisyDetector(double miss_rate, double confusion_rate, int num_types);
  void Reset(uint64_t seed, size_t num_objects);  // a new generator; no type reported yet
  bool Misses();                                  // this look misses the object it is asked about
  int ReportedType(int object, int true_type);    // drawn at the first detection, kept from then on

 private:
  double miss_rate_, confusion_rate_;
  int num_types_;
  Rng rng_;
  std::vector<int> reported_type_;  // by object: the type its first detection reported, -1 before that
};

}  // namespace rummage
