// The searcher's belief over all containers: what has been seen (objects, free space) and, per container, the
// cached posterior and Algorithm-1 estimate, recomputed only for the container an observation changed.
#pragma once

#include <memory>
#include <vector>

#include "env/world.h"
#include "inference/catalog.h"
#include "inference/container_belief.h"

namespace rummage {

struct SeenObject {
  int id = -1;
  int type = -1;
  int container = -1;
  Box3 box;
  bool removed = false;
};

class SearchBelief {
 public:
  // The prior's types must be the catalog's, in the catalog's order (type index = catalog index).
  SearchBelief(const CompositionPrior& prior, const Catalog& catalog, const std::vector<ContainerGeometry>& containers,
               const PosteriorOptions& options);

  // Adds newly seen objects (they count towards their container's composition and occupy space) and free space.
  void Apply(const Observation& observation);
  void MarkRemoved(int object);

  int num_containers() const { return static_cast<int>(containers_.size()); }
  ContainerBelief& container(int c) { return *containers_[static_cast<size_t>(c)]; }
  const std::vector<SeenObject>& seen() const { return seen_; }
  // Seen, not removed objects of container c.
  std::vector<const SeenObject*> PresentIn(int c) const;
  const SeenObject* Find(int object) const;

 private:
  std::vector<std::unique_ptr<ContainerBelief>> containers_;
  std::vector<SeenObject> seen_;
};

}  // namespace rummage
