#include "env/noisy_detector.h"

namespace rummage {

NoisyDetector::NoisyDetector(double miss_rate, double confusion_rate, int num_types)
    : miss_rate_(miss_rate), confusion_rate_(confusion_rate), num_types_(num_types), rng_(0) {}

void NoisyDetector::Reset(uint64_t seed, size_t num_objects) {
  rng_.Seed(seed);
  reported_type_.assign(num_objects, -1);
}

bool NoisyDetector::Misses() { return miss_rate_ > 0.0 && rng_.Uniform() < miss_rate_; }

int NoisyDetector::ReportedType(int object, int true_type) {
  int& reported = reported_type_[static_cast<size_t>(object)];
  if (reported < 0) {
    reported = true_type;
    if (num_types_ > 1 && confusion_rate_ > 0.0 && rng_.Uniform() < confusion_rate_) {
      const int other = static_cast<int>(rng_.Below(static_cast<uint64_t>(num_types_ - 1)));
      reported = other < reported ? other : other + 1;
    }
  }
  return reported;
}

}  // namespace rummage
