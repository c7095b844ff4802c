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

}  // namespace rummage
