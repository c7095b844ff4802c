// What every world built on a Domain shares: its containers come from the domain, and it keeps which objects the
// searcher has seen and which are removed, from which the removable ones follow (Domain::RemovableObjects). The
// shelf world and the MuJoCo world derive from it; they differ in how they see and how they remove.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "env/domain.h"
#include "env/world.h"

namespace rummage {

class DomainWorld : public World {
 public:
  // ActionCost of what the searcher cannot ask for (World::ActionCost).
  static constexpr double kUnaskable = std::numeric_limits<double>::infinity();
  int num_containers() const override { return static_cast<int>(domain_.containers.size()); }
  const ContainerGeometry& container(int c) const override { return domain_.containers[static_cast<size_t>(c)]; }
  std::vector<int> RemovableObjects(int container) const override {
    return domain_.RemovableObjects(container, seen_, removed_);
  }

  const Domain& domain() const { return domain_; }
  // Whether the searcher may ask to take `object` out: seen and not yet removed (any id, negative or past the last,
  // is answered; false for those).
  bool SearcherMayAskToRemove(int object) const {
    return object >= 0 && object < static_cast<int>(seen_.size()) && seen_[static_cast<size_t>(object)] &&
           !removed_[static_cast<size_t>(object)];
  }
  bool IsSeen(int object) const { return seen_[static_cast<size_t>(object)]; }
  bool IsRemoved(int object) const { return removed_[static_cast<size_t>(object)]; }
  // How many objects are out: which side-table slot the next one takes, and which scene a plan was made for.
  int NumRemoved() const { return static_cast<int>(std::count(removed_.begin(), removed_.end(), true)); }

 protected:
  explicit DomainWorld(const Domain& domain) : domain_(domain) {}
  // Nothing seen, nothing removed: what Reset starts from.
  void ForgetSeenAndRemoved() {
    seen_.assign(domain_.objects.size(), false);
    removed_.assign(domain_.objects.size(), false);
  }

  const Domain& domain_;  // must outlive the world
  std::vector<bool> seen_, removed_;  // by object
};

}  // namespace rummage
