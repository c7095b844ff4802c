#include "env/search_task.h"

namespace rummage {

bool SearchTask::Reports(const Observation& observation) const {
  for (const ObjectSighting& s : observation.objects) {
    if (s.type == target_type_) return true;
  }
  return false;
}

bool SearchTask::ReportsRealTarget(const Observation& observation) const {
  for (const ObjectSighting& s : observation.objects) {
    if (s.type != target_type_) continue;
    if (truth_ == nullptr) return true;
    if (s.object >= 0 && s.object < static_cast<int>(truth_->objects.size()) &&
        truth_->objects[static_cast<size_t>(s.object)].type == target_type_) {
      return true;
    }
  }
  return false;
}

}  // namespace rummage
