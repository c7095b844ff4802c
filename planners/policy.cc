#include "planners/policy.h"

#include <algorithm>

namespace rummage {

std::vector<int> SearchContext::RemovableObjects(int container) const {
  std::vector<int> ids = world.RemovableObjects(container);
  std::erase_if(ids, [&](int id) {
    return std::find(refused_objects.begin(), refused_objects.end(), id) != refused_objects.end();
  });
  return ids;
}

std::vector<double> ProbabilityOfTheOneTarget(const std::vector<double>& p_target) {
  std::vector<double> odds(p_target.size(), 0.0);
  for (size_t c = 0; c < p_target.size(); ++c) {
    if (p_target[c] >= 1.0) {
      std::vector<double> certain(p_target.size(), 0.0);
      certain[c] = 1.0;
      return certain;
    }
    odds[c] = p_target[c] > 0.0 ? p_target[c] / (1.0 - p_target[c]) : 0.0;
  }
  double sum = 0.0;
  for (double o : odds) sum += o;
  if (sum > 0.0) {
    for (double& o : odds) o /= sum;
  }
  return odds;
}

double ProbabilityOfSomeTarget(const std::vector<double>& p_target) {
  double none = 1.0;
  for (double p : p_target) none *= 1.0 - std::clamp(p, 0.0, 1.0);
  return 1.0 - none;
}

std::vector<double> ProbabilityGivenSomeTarget(const std::vector<double>& p_target) {
  const double some = ProbabilityOfSomeTarget(p_target);
  std::vector<double> given(p_target.size(), 0.0);
  if (some <= 0.0) return given;
  for (size_t c = 0; c < p_target.size(); ++c) given[c] = std::min(1.0, std::clamp(p_target[c], 0.0, 1.0) / some);
  return given;
}

}  // namespace rummage
