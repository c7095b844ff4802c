#include "planners/policies/particle_world.h"

#include <algorithm>
#include <limits>

namespace rummage {

ParticleContainer::ParticleContainer(const ContainerGeometry& geometry, std::vector<ParticleObject> objects)
    : grid_{geometry.Cells()[0], geometry.resolution, geometry.interior[1]}, objects_(std::move(objects)) {}

std::vector<int> ParticleContainer::Removable() const {
  std::vector<int> out;
  for (size_t i = 0; i < objects_.size(); ++i) {
    const ParticleObject& o = objects_[i];
    if (!o.seen || o.removed) continue;
    bool blocked = false;
    for (size_t j = 0; j < objects_.size() && !blocked; ++j) {
      blocked = j != i && !objects_[j].removed && BlocksRemoval(objects_[j].box, o.box);
    }
    if (!blocked) out.push_back(static_cast<int>(i));
  }
  return out;
}

bool ParticleContainer::Remove(int i, int target_type) {
  ParticleObject& removed = objects_[static_cast<size_t>(i)];
  removed.removed = true;
  boxes_.clear();
  owners_.clear();
  for (size_t j = 0; j < objects_.size(); ++j) {
    if (objects_[j].removed) continue;
    boxes_.push_back(objects_[j].box);
    owners_.push_back(static_cast<int>(j));
  }
  RaysThroughFace(grid_, removed.box, &rays_);
  bool target = false;
  for (int ray : rays_) {
    const RayHit hit = CastOneRay(grid_, ray, boxes_, {});
    if (hit.box < 0) continue;
    ParticleObject& seen = objects_[static_cast<size_t>(owners_[static_cast<size_t>(hit.box)])];
    seen.seen = true;
    target |= seen.type == target_type;
  }
  return target;
}

bool ParticleContainer::HasUnseen() const {
  for (const ParticleObject& o : objects_) {
    if (!o.seen && !o.removed) return true;
  }
  return false;
}

int ParticleContainer::LargestFront(const std::vector<int>& candidates) const {
  int best = -1;
  double best_area = -1;
  for (int i : candidates) {
    const Box3& b = objects_[static_cast<size_t>(i)].box;
    const double area = (b.max[0] - b.min[0]) * (b.max[2] - b.min[2]);
    if (area > best_area + 1e-12) {
      best = i;
      best_area = area;
    }
  }
  return best;
}

bool ParticleContainer::HasType(int type) const {
  for (const ParticleObject& o : objects_) {
    if (!o.removed && o.type == type) return true;
  }
  return false;
}

double ParticleContainer::CheapestViewCost(int target_type) const {
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> rays;
  std::vector<char> needed(objects_.size());
  std::vector<size_t> stack;
  for (size_t t = 0; t < objects_.size(); ++t) {
    const ParticleObject& goal = objects_[t];
    if (goal.removed || goal.type != target_type) continue;
    if (goal.seen) return 0.0;
    RaysThroughFace(grid_, goal.box, &rays);
    for (int ray : rays) {
      const double x = (ray + 0.5) * grid_.resolution;
      std::fill(needed.begin(), needed.end(), 0);
      stack.clear();
      // What stands on the line of sight in front of the goal, then, to a fixed point, what blocks taking one out.
      for (size_t j = 0; j < objects_.size(); ++j) {
        const Box3& b = objects_[j].box;
        if (j != t && !objects_[j].removed && x >= b.min[0] && x < b.max[0] && b.min[1] < goal.box.min[1]) {
          needed[j] = 1;
          stack.push_back(j);
        }
      }
      while (!stack.empty()) {
        const size_t o = stack.back();
        stack.pop_back();
        for (size_t j = 0; j < objects_.size(); ++j) {
          if (!needed[j] && !objects_[j].removed && BlocksRemoval(objects_[j].box, objects_[o].box)) {
            needed[j] = 1;
            stack.push_back(j);
          }
        }
      }
      double cost = 0;
      for (size_t j = 0; j < objects_.size(); ++j) cost += needed[j] ? objects_[j].cost : 0.0;
      best = std::min(best, cost);
    }
  }
  return best;
}

}  // namespace rummage
