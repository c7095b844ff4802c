// One container of a sampled world for the lookahead policy: the objects the searcher has seen there and one
// sample of its hidden contents (a packed configuration of Algorithm 1, or the truth), simulated with the shelf
// world's documented rules (core/front_view.h): an object can be taken out when nothing present stands in front of
// it, and a removal opens the lines of sight through its front face, whose first hits are then seen. In the
// rendered world this is an approximation of what its camera sees.
#pragma once

#include <vector>

#include "core/box.h"
#include "core/front_view.h"
#include "inference/container.h"

namespace rummage {

struct ParticleObject {
  Box3 box;
  int type = -1;
  int id = -1;      // the world's id (seen objects, or the truth's), -1 for a sampled one
  double cost = 1;  // what taking it out costs
  bool seen = false, removed = false;
};

class ParticleContainer {
 public:
  ParticleContainer(const ContainerGeometry& geometry, std::vector<ParticleObject> objects);

  // Indices of the objects that can be taken out now: seen, present, nothing present in front of them.
  std::vector<int> Removable() const;
  // Takes object i out; returns whether a target of type target_type came into view.
  bool Remove(int i, int target_type);
  // Whether some present object has not been seen (something may still hide here).
  bool HasUnseen() const;
  // Among `candidates`, the one with the largest front face (width x height), the first on a tie: the built-in
  // policies' choice within a container.
  int LargestFront(const std::vector<int>& candidates) const;
  bool HasType(int type) const;
  // The least total cost of removals after which a present target of target_type is in view (every present object
  // on one of its lines of sight in front of it, and what blocks their removal, taken out): the oracle's plan
  // within this container. 0 when one is seen already, infinity when none is present.
  double CheapestViewCost(int target_type) const;
  const std::vector<ParticleObject>& objects() const { return objects_; }

 private:
  FrontViewGrid grid_;
  std::vector<ParticleObject> objects_;
  std::vector<Box3> boxes_;   // scratch: present boxes for ray casting
  std::vector<int> owners_;   // scratch: their object indices
  std::vector<int> rays_;
};

}  // namespace rummage
