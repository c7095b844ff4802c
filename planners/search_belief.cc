#include "planners/search_belief.h"

#include "core/error.h"

namespace rummage {

SearchBelief::SearchBelief(const CompositionPrior& prior, const Catalog& catalog,
                           const std::vector<ContainerGeometry>& containers, const PosteriorOptions& options) {
  if (prior.num_types() != catalog.size()) {
    throw InputError("prior", "types", "the prior must cover the catalog's types in the catalog's order");
  }
  for (size_t t = 0; t < catalog.size(); ++t) {
    if (prior.types()[t] != catalog.type(t).name) {
      throw InputError("prior", "types[" + std::to_string(t) + "]", "expected '" + catalog.type(t).name + "'");
    }
  }
  const auto sizes = TemplateSizes(prior, catalog, "prior");
  for (const ContainerGeometry& geometry : containers) {
    containers_.push_back(std::make_unique<ContainerBelief>(prior, sizes, geometry, options));
  }
}

void SearchBelief::Apply(const Observation& observation) {
  std::vector<std::vector<Box3>> free(containers_.size()), occupied(containers_.size());
  for (const FreeSpaceSighting& f : observation.free_space) free[static_cast<size_t>(f.container)].push_back(f.box);
  for (const ObjectSighting& o : observation.objects) {
    if (Find(o.object) != nullptr) continue;
    seen_.push_back({o.object, o.type, o.container, o.box, false});
    containers_[static_cast<size_t>(o.container)]->AddObserved(o.type);
    occupied[static_cast<size_t>(o.container)].push_back(o.box);
  }
  const auto cells = observation.posed_boxes ? UnobservedSpace::BoxCells::kByCentre : UnobservedSpace::BoxCells::kOverlapped;
  for (size_t c = 0; c < containers_.size(); ++c) containers_[c]->MarkBoxes(free[c], occupied[c], cells);
  for (const PointCloudSighting& cloud : observation.clouds) {
    containers_[static_cast<size_t>(cloud.container)]->InsertPointCloud(cloud.points, cloud.origin, cloud.max_range);
  }
}

void SearchBelief::MarkRemoved(int object) {
  for (SeenObject& s : seen_) {
    if (s.id == object) s.removed = true;
  }
}

std::vector<const SeenObject*> SearchBelief::PresentIn(int c) const {
  std::vector<const SeenObject*> present;
  for (const SeenObject& s : seen_) {
    if (s.container == c && !s.removed) present.push_back(&s);
  }
  return present;
}

const SeenObject* SearchBelief::Find(int object) const {
  for (const SeenObject& s : seen_) {
    if (s.id == object) return &s;
  }
  return nullptr;
}

}  // namespace rummage
