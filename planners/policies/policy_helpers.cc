#include "planners/policies/policy_helpers.h"

#include <cmath>

#include "core/front_view.h"

namespace rummage {

std::vector<int> ContainersWithRemovableObjects(const SearchContext& context) {
  std::vector<int> containers;
  for (int c = 0; c < context.world.num_containers(); ++c) {
    if (!context.RemovableObjects(c).empty()) containers.push_back(c);
  }
  return containers;
}

std::vector<int> NonEmptyContainers(SearchContext& context) {
  std::vector<int> containers;
  for (int c : ContainersWithRemovableObjects(context)) {
    // Unobserved space that could hide an object of some type, not any unknown cell: a map that keeps partly seen
    // cells unknown (the rendered world's) always has slivers left along the shadows' edges.
    const PackingSpace& space = context.belief.container(c).Packing();
    bool room = false;
    for (int t = 0; t < space.num_templates() && !room; ++t) room = space.fits_empty(t);
    if (room) containers.push_back(c);
  }
  return containers;
}

int LargestFrontObject(const SearchContext& context, int container) {
  int best = -1;
  double best_area = -1.0;
  for (int id : context.RemovableObjects(container)) {
    const SeenObject* seen = context.belief.Find(id);
    if (seen == nullptr) continue;
    const double area = (seen->box.max[0] - seen->box.min[0]) * (seen->box.max[2] - seen->box.min[2]);
    if (area > best_area + 1e-12 || (std::abs(area - best_area) <= 1e-12 && id < best)) {
      best = id;
      best_area = area;
    }
  }
  return best;
}

int ArgmaxWithRandomTies(const std::vector<double>& scores, Rng& rng) {
  int best = -1, ties = 0;
  for (int i = 0; i < static_cast<int>(scores.size()); ++i) {
    const double s = scores[static_cast<size_t>(i)];
    if (best < 0 || s > scores[static_cast<size_t>(best)] + 1e-12) {
      best = i;
      ties = 1;
    } else if (std::abs(s - scores[static_cast<size_t>(best)]) <= 1e-12) {
      // Reservoir choice among equal scores: each tie is kept with probability 1 / (number seen).
      ++ties;
      if (rng.Below(static_cast<uint64_t>(ties)) == 0) best = i;
    }
  }
  return best;
}

std::vector<double> TargetTheta(SearchContext& context) {
  std::vector<double> theta;
  for (int c = 0; c < context.belief.num_containers(); ++c) {
    theta.push_back(context.belief.container(c).Posterior(context.rng).Mean()[context.target_type]);
  }
  return theta;
}

std::vector<double> TargetProbability(SearchContext& context, bool keep_configurations) {
  std::vector<double> p;
  for (int c = 0; c < context.belief.num_containers(); ++c) {
    const ContentsEstimate& estimate = context.belief.container(c).Estimate(context.rng, keep_configurations);
    p.push_back(estimate.p_in[static_cast<size_t>(context.target_type)]);
  }
  return p;
}

RevealPrediction PredictReveal(SearchContext& context, int object) {
  const SeenObject* removed = context.belief.Find(object);
  RevealPrediction prediction;
  if (removed == nullptr) return prediction;
  const int c = removed->container;
  ContainerBelief& belief = context.belief.container(c);
  const ContentsEstimate& estimate = belief.Estimate(context.rng, /*keep_configurations=*/true);
  if (estimate.configurations.empty()) return prediction;
  const ContainerGeometry& geometry = belief.geometry();
  const std::array<int, 3> cells = geometry.Cells();
  const FrontViewGrid grid{cells[0], geometry.resolution, geometry.interior[1]};
  std::vector<int> rays;
  RaysThroughFace(grid, removed->box, &rays);
  // Known objects that stay, then each configuration's hidden objects.
  std::vector<Box3> known;
  for (const SeenObject* s : context.belief.PresentIn(c)) {
    if (s->id != object) known.push_back(s->box);
  }
  std::vector<Box3> boxes;
  std::vector<bool> is_target;
  int revealed = 0, hidden_after = 0;
  for (const std::vector<Placement>& configuration : estimate.configurations) {
    bool has_target = false;
    for (const Placement& p : configuration) has_target |= p.type == context.target_type;
    if (!has_target) continue;
    boxes = known;
    is_target.assign(known.size(), false);
    for (const Placement& p : configuration) {
      boxes.push_back(p.ToBox(geometry.resolution));
      is_target.push_back(p.type == context.target_type);
    }
    bool seen = false;
    for (int ray : rays) {
      const RayHit hit = CastOneRay(grid, ray, boxes, {});
      if (hit.box >= 0 && is_target[static_cast<size_t>(hit.box)]) {
        seen = true;
        break;
      }
    }
    (seen ? revealed : hidden_after) += 1;
  }
  const double n = static_cast<double>(estimate.configurations.size());
  prediction.p_reveal = revealed / n;
  prediction.p_hidden_after = hidden_after / n;
  return prediction;
}

double PresenceEntropy(double p) {
  if (!(p > 0.0) || !(p < 1.0)) return 0.0;
  return -p * std::log(p) - (1.0 - p) * std::log1p(-p);
}

}  // namespace rummage
