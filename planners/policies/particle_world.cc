#include "planners/policies/particle_world.h"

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

}  // namespace rummage
