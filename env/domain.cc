#include "env/domain.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/front_view.h"
#include "core/json_io.h"

namespace rummage {

std::vector<int> Domain::ObjectsIn(int c) const {
  std::vector<int> ids;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].container == c) ids.push_back(static_cast<int>(i));
  }
  return ids;
}

bool Domain::RemovalBlocked(int object, const std::vector<bool>& removed, const std::vector<bool>* among) const {
  const DomainObject& o = objects[static_cast<size_t>(object)];
  for (int other : ObjectsIn(o.container)) {
    const size_t i = static_cast<size_t>(other);
    if (other != object && !removed[i] && (among == nullptr || (*among)[i]) &&
        BlocksRemoval(objects[i].box, o.box)) {
      return true;
    }
  }
  return false;
}

Refusal Domain::RemovalRefusal(int object, const std::vector<bool>& seen, const std::vector<bool>& removed,
                               std::string* text) const {
  const auto refuse = [&](Refusal refusal, const std::string& why) {
    if (text != nullptr) *text = why;
    return refusal;
  };
  const std::string name = "object " + std::to_string(object);
  if (object < 0) return refuse(Refusal::kNoSuchObject, name + " does not exist (ids are never negative)");
  // Past the last id or not yet seen: the same refusal and the same words, so that asking reveals nothing of which
  // hidden ids exist (and so how many objects hide).
  if (object >= static_cast<int>(objects.size()) || !seen[static_cast<size_t>(object)]) {
    return refuse(Refusal::kNotSeen, name + " has not been seen");
  }
  if (removed[static_cast<size_t>(object)]) return refuse(Refusal::kAlreadyRemoved, name + " was already removed");
  if (RemovalBlocked(object, removed)) return refuse(Refusal::kBlocked, name + ": another object is in front of it");
  return refuse(Refusal::kNone, "");
}

std::vector<int> Domain::RemovableObjects(int c, const std::vector<bool>& seen, const std::vector<bool>& removed) const {
  std::vector<int> ids;
  for (int id : ObjectsIn(c)) {
    const size_t i = static_cast<size_t>(id);
    if (seen[i] && !removed[i] && !RemovalBlocked(id, removed, &seen)) ids.push_back(id);
  }
  return ids;
}

nlohmann::json Domain::ToJson(const Catalog& catalog) const {
  nlohmann::json containers_json = nlohmann::json::array(), objects_json = nlohmann::json::array();
  for (const ContainerGeometry& c : containers) {
    containers_json.push_back({{"name", c.name}, {"interior", c.interior}, {"resolution", c.resolution}});
  }
  for (const DomainObject& o : objects) {
    objects_json.push_back({{"type", catalog.type(static_cast<size_t>(o.type)).name},
                            {"container", o.container},
                            {"box", {o.box.min[0], o.box.min[1], o.box.min[2], o.box.max[0], o.box.max[1], o.box.max[2]}}});
  }
  return {{"target", catalog.type(static_cast<size_t>(target_type)).name},
          {"containers", containers_json},
          {"objects", objects_json}};
}

Domain Domain::FromJson(const nlohmann::json& json, const Catalog& catalog, const std::string& source) {
  const JsonField root(json, source);
  root.ExpectOnlyKeys({"description", "target", "containers", "objects"});
  Domain domain;
  const JsonField target = root["target"];
  domain.target_type = static_cast<int>(catalog.IndexOf(target.AsString(), source, "target"));
  const JsonField containers = root["containers"];
  containers.ExpectArray();
  if (containers.Size() > kMaxContainers) containers.Fail("more than " + std::to_string(kMaxContainers) + " containers");
  for (size_t c = 0; c < containers.Size(); ++c) {
    // What a container file may say beyond its geometry (known free or occupied space) has no meaning in a domain.
    containers[c].ExpectOnlyKeys({"name", "interior", "resolution"});
    const ContainerDescription description = ContainerDescription::FromJson(containers[c]);
    domain.containers.push_back(description.geometry);
  }
  const JsonField objects = root["objects"];
  objects.ExpectArray();
  if (objects.Size() > kMaxObjects) objects.Fail("more than " + std::to_string(kMaxObjects) + " objects");
  for (size_t i = 0; i < objects.Size(); ++i) {
    const JsonField o = objects[i];
    o.ExpectOnlyKeys({"type", "container", "box"});
    DomainObject object;
    object.type = static_cast<int>(catalog.IndexOf(o["type"].AsString(), source, o["type"].path()));
    const int64_t container = o["container"].AsNonNegativeInt();
    if (container >= static_cast<int64_t>(domain.containers.size())) o["container"].Fail("no such container");
    object.container = static_cast<int>(container);
    const std::vector<double> v = o["box"].AsFiniteDoubles(6);
    object.box = Box3{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    domain.objects.push_back(object);
  }
  domain.Validate(catalog, source);
  return domain;
}

void Domain::Validate(const Catalog& catalog, const std::string& source) const {
  if (containers.empty()) throw InputError(source, "containers", "expected at least one container");
  bool target_present = false;
  for (size_t i = 0; i < objects.size(); ++i) {
    const DomainObject& o = objects[i];
    const std::string field = "objects[" + std::to_string(i) + "].box";
    if (o.type < 0 || o.type >= static_cast<int>(catalog.size())) {
      throw InputError(source, "objects[" + std::to_string(i) + "].type", "unknown object type");
    }
    if (o.container < 0 || o.container >= static_cast<int>(containers.size())) {
      throw InputError(source, "objects[" + std::to_string(i) + "].container", "no such container");
    }
    if (o.box.IsEmpty()) throw InputError(source, field, "expected max > min on every axis");
    // The box is the type's bounding box, upright, either as listed or turned by 90 degrees about z (1 mm slack).
    const ObjectType& type = catalog.type(static_cast<size_t>(o.type));
    const double w = o.box.max[0] - o.box.min[0], d = o.box.max[1] - o.box.min[1], h = o.box.max[2] - o.box.min[2];
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-3; };
    if (!near(h, type.size[2]) || !((near(w, type.size[0]) && near(d, type.size[1])) ||
                                    (near(w, type.size[1]) && near(d, type.size[0])))) {
      throw InputError(source, field,
                       fmt::format("impossible geometry: a {:.3f} x {:.3f} x {:.3f} m box for a '{}', which is {} x {} x {} m",
                                   w, d, h, type.name, type.size[0], type.size[1], type.size[2]));
    }
    const ContainerGeometry& c = containers[static_cast<size_t>(o.container)];
    if (!c.InteriorBox().Contains(o.box, 1e-6)) {
      throw InputError(source, field, "impossible geometry: object sticks out of container '" + c.name + "'");
    }
    if (std::abs(o.box.min[2]) > 1e-6) throw InputError(source, field, "impossible geometry: object is not on the floor");
    for (size_t j = 0; j < i; ++j) {
      if (objects[j].container == o.container && objects[j].box.Overlaps(o.box)) {
        // Touching is fine; overlapping by more than a micrometre is not.
        Box3 shrunk = o.box;
        for (int k = 0; k < 3; ++k) {
          shrunk.min[k] += 1e-6;
          shrunk.max[k] -= 1e-6;
        }
        if (objects[j].box.Overlaps(shrunk)) {
          throw InputError(source, field, "impossible geometry: overlaps objects[" + std::to_string(j) + "]");
        }
      }
    }
    target_present |= o.type == target_type;
  }
  if (!target_present) throw InputError(source, "target", "no object of the target type is in the domain");
}

}  // namespace rummage
