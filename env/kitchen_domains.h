// The domain generator of the paper's Section IV experiment: a fixed universe of 9 kitchen types, 10 containers
// of fixed varied sizes, and contents drawn from a documented ground-truth co-occurrence model.
//
// Ground truth: each container gets a theme (drinkware, dishes, pantry, cleaning, cookware) with fixed
// probabilities; its composition is theta ~ Dirichlet(concentration * theme mean), so types of one theme co-occur.
// It is then filled as people fill shelves: types drawn from theta are placed back to front, left to right, side by
// side across the shelf with a random 0-2 cm depth gap, until a drawn type does not fit or the footprints cover a random fraction
// (uniform in [min_fill, max_fill]) of the floor. The target is always hidden at the start: a target object in
// the front layer is replaced by the largest non-target type that fits in its place. If then no container hides
// a target, one container (chosen with probability proportional to its theta of the target, among those where the
// target fits) is refilled with the target drawn first, so it sits at the back, until what is drawn in front of it
// hides it (after 20 failures the container is filled to the brim instead, a last resort).
// Training containers come from the same model, unless training_shift moves it: each theme's mean composition for
// training is then (1 - s) x its own + s x the next theme's (drinkware -> dishes -> pantry -> cleaning -> cookware ->
// drinkware), so the prior learns co-occurrences that differ from the test domains' (a robot moved to a new
// kitchen); the total variation between the two means of a theme is s x that between the theme and the next
// (ThemeMean). depth_scale deepens (or shallows) every container.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/random.h"
#include "env/domain.h"
#include "inference/catalog.h"
#include "inference/packing.h"
#include "inference/prior_fit.h"

namespace rummage {

struct KitchenDomainOptions {
  int containers = 10;            // how many of the fixed containers to use, 1..10
  double resolution = 0.02;       // map resolution of each container, metres
  double min_fill = 0.25;         // floor fraction at which filling may stop, in (0, 1]
  double max_fill = 0.7;
  double concentration = 6.0;     // Dirichlet concentration around the theme mean, > 0
  double depth_scale = 1.0;       // every container's depth times this, in [0.5, 3]
  double training_shift = 0.0;    // how far the training containers' themes move to the next theme's, in [0, 1]

  // A suite's "generator" block (beside its name and training_containers, which the suite reads), each key named
  // once.
  static const OptionList<KitchenDomainOptions>& Fields();
};

class KitchenDomainGenerator {
 public:
  // Throws InputError(source, "catalog", ...) if the catalog lacks one of the 9 kitchen types.
  KitchenDomainGenerator(const Catalog& catalog, const KitchenDomainOptions& options, const std::string& source);

  // Domain `index` of a suite: a function of (seed, index, target) only. Throws InputError if the target fits in
  // no container.
  Domain Generate(uint64_t seed, uint64_t index, int target_type) const;
  // Fully observed example containers for the maximum-likelihood prior.
  std::vector<TypeCounts> TrainingContainers(uint64_t seed, int count) const;

  const std::vector<ContainerGeometry>& containers() const { return containers_; }
  // Whether the type fits in an empty container c.
  bool Fits(int type, int c) const;
  static constexpr int kThemes = 5;
  // Theme t's mean composition (per catalog type) for test domains, or for training containers (training_shift).
  const std::vector<double>& ThemeMean(int theme, bool training) const;

 private:
  struct Theme {
    const char* name;
    double probability;
    std::vector<double> mean;           // per catalog type
    std::vector<double> training_mean;  // the same, moved by training_shift
  };
  std::vector<DomainObject> Fill(int c, const std::vector<double>& theta, int forced_first, bool brim, Rng& rng) const;
  std::vector<double> DrawComposition(Rng& rng, bool training = false) const;
  DomainObject PlaceInSlot(int type, int c, const Placement& slot, Rng& rng) const;
  std::vector<int> VisibleTargets(const std::vector<DomainObject>& objects, int c, int target_type) const;
  void HideTargets(std::vector<DomainObject>& objects, int c, int target_type) const;

  const Catalog& catalog_;
  KitchenDomainOptions options_;
  std::string source_;
  std::vector<ContainerGeometry> containers_;
  std::vector<Theme> themes_;
  std::vector<std::unique_ptr<PackingSpace>> fill_spaces_;  // per container, empty, at 1 cm
};

}  // namespace rummage
