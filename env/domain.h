// A search domain: containers with their true contents and the target type. The one description both worlds
// instantiate (the shelf simulator and MuJoCo scenes); see docs/formats.md.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/box.h"
#include "env/world.h"
#include "inference/catalog.h"
#include "inference/container.h"

namespace rummage {

struct DomainObject {
  int type = -1;       // catalog index
  int container = -1;  // index into Domain::containers
  Box3 box;            // container frame, resting on the floor (min z = 0)
};

struct Domain {
  // Documented limits of domain files (docs/formats.md).
  static constexpr size_t kMaxContainers = 100, kMaxObjects = 5000;

  std::vector<ContainerGeometry> containers;
  std::vector<DomainObject> objects;  // object id = index
  int target_type = -1;

  // Objects of container c, in id order.
  std::vector<int> ObjectsIn(int c) const;
  // Whether an object not yet removed stands in the way of taking `object` out (core/front_view.h); with
  // `among`, only objects flagged there count (e.g. the seen ones).
  bool RemovalBlocked(int object, const std::vector<bool>& removed, const std::vector<bool>* among = nullptr) const;
  // Why `object` cannot be taken out now (Refusal::kNone if it can): a negative id (kNoSuchObject), not seen (an id
  // past the last object too: kNotSeen, in the same words, so that refusals reveal no hidden id), already removed,
  // or blocked by any object, seen or not (the physical truth, which a robot finds by trying). Both worlds apply
  // this rule, with their own seen/removed flags per object id; `text` (optional) gets a one-line reason naming
  // the object.
  Refusal RemovalRefusal(int object, const std::vector<bool>& seen, const std::vector<bool>& removed,
                         std::string* text = nullptr) const;
  // What the searcher may ask to take out of container c (World::RemovableObjects): seen, not removed, and no
  // seen object in front, in id order. Unseen blockers are left for Step to find, so the list reveals nothing
  // the searcher has not seen.
  std::vector<int> RemovableObjects(int c, const std::vector<bool>& seen, const std::vector<bool>& removed) const;

  nlohmann::json ToJson(const Catalog& catalog) const;
  // Validates type names, containers, and geometry: every object inside its container, on the floor, not
  // overlapping another; at least one target object. Throws InputError(source, field, ...).
  static Domain FromJson(const nlohmann::json& json, const Catalog& catalog, const std::string& source);
  void Validate(const Catalog& catalog, const std::string& source) const;
};

}  // namespace rummage
