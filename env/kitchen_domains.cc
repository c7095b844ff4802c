#include "env/kitchen_domains.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/front_view.h"
#include "core/random.h"
#include "inference/packing.h"

namespace rummage {
namespace {

// Interior sizes (width, depth, height) of the ten fixed containers: deep and shallow, tall and low, so that the
// large types fit in some of them only.
constexpr std::array<std::array<double, 3>, 10> kContainerSizes = {{{0.48, 0.34, 0.30},
                                                                    {0.60, 0.30, 0.25},
                                                                    {0.40, 0.38, 0.35},
                                                                    {0.56, 0.26, 0.20},
                                                                    {0.36, 0.36, 0.40},
                                                                    {0.64, 0.34, 0.30},
                                                                    {0.44, 0.24, 0.30},
                                                                    {0.40, 0.28, 0.14},
                                                                    {0.52, 0.38, 0.30},
                                                                    {0.36, 0.30, 0.25}}};

// Theme name, probability, then weights over the kitchen types (normalised below).
struct ThemeSpec {
  const char* name;
  double probability;
  std::vector<std::pair<const char*, double>> weights;
};

const std::vector<ThemeSpec>& ThemeSpecs() {
  static const std::vector<ThemeSpec> specs = {
      {"drinkware", 0.25, {{"cup", 0.45}, {"glass", 0.40}, {"bowl", 0.10}}},
      {"dishes", 0.25, {{"bowl", 0.35}, {"plate_stack", 0.30}, {"cup", 0.25}, {"glass", 0.10}}},
      {"pantry", 0.25, {{"can", 0.35}, {"spice_jar", 0.35}, {"cereal_box", 0.30}}},
      {"cleaning", 0.13, {{"detergent", 0.70}, {"spice_jar", 0.15}, {"can", 0.15}}},
      {"cookware", 0.12, {{"pot", 0.40}, {"bowl", 0.25}, {"plate_stack", 0.15}, {"detergent", 0.20}}}};
  return specs;
}

constexpr const char* kKitchenTypes[] = {"cup", "glass", "bowl", "plate_stack", "can",
                                         "spice_jar", "cereal_box", "detergent", "pot"};
constexpr double kBackgroundWeight = 0.01;  // every type appears now and then anywhere
constexpr int kGapCells = 2;             // random depth gap 0..2 cm around each object when filling
constexpr double kFillResolution = 0.01;


}  // namespace

const OptionList<KitchenDomainOptions>& KitchenDomainOptions::Fields() {
  static const OptionList<KitchenDomainOptions> list =
      OptionList<KitchenDomainOptions>()
          .Int("containers", [](auto& o) -> auto& { return o.containers; }, Bounds::Closed(1, 10), "",
               "how many of the 10 fixed containers each domain has")
          .Number("resolution", [](auto& o) -> auto& { return o.resolution; }, Bounds::Closed(0.005, 0.05), "metres",
                  "each container's map resolution (dividing every container width)")
          .Number("min_fill", [](auto& o) -> auto& { return o.min_fill; }, Bounds::OpenClosed(0, 1), "",
                  "the floor fraction at which filling may stop")
          .Number("max_fill", [](auto& o) -> auto& { return o.max_fill; }, Bounds::OpenClosed(0, 1), "",
                  "the floor fraction at which filling stops")
          .Number("concentration", [](auto& o) -> auto& { return o.concentration; },
                  Bounds{0, std::numeric_limits<double>::infinity(), true, false, false}, "",
                  "Dirichlet concentration of each container's composition around its theme")
          .Number("depth_scale", [](auto& o) -> auto& { return o.depth_scale; }, Bounds::Closed(0.5, 3), "",
                  "every container's depth times this (the dense tier's deeper cupboards)")
          .Number("training_shift", [](auto& o) -> auto& { return o.training_shift; }, Bounds::Closed(0, 1), "",
                  "how far each theme of the training containers moves towards the next theme (the misspecified "
                  "tier: 0 = the test domains' model)")
          .Rule([](const KitchenDomainOptions& o) -> std::optional<OptionProblem> {
            if (o.min_fill <= o.max_fill) return std::nullopt;
            return OptionProblem{"min_fill", "min_fill must not exceed max_fill"};
          });
  return list;
}

KitchenDomainGenerator::KitchenDomainGenerator(const Catalog& catalog, const KitchenDomainOptions& options,
                                               const std::string& source)
    : catalog_(catalog), options_(options), source_(source) {
  KitchenDomainOptions::Fields().Check(options_, source, "generator.");
  for (const char* name : kKitchenTypes) {
    if (!catalog_.Find(name)) {
      throw InputError(source, "catalog", std::string("the kitchen generator needs object type '") + name + "'");
    }
  }
  // Filling packs at 1 cm with templates deepened by a gap of 0, 1 or 2 cm: template index = type * 3 + gap.
  // Objects stand side by side across the shelf (no gaps to peek through) but at uneven depths.
  std::vector<std::array<double, 3>> templates;
  for (const ObjectType& t : catalog_.types()) {
    for (int gap = 0; gap <= kGapCells; ++gap) {
      templates.push_back({t.size[0], t.size[1] + gap * kFillResolution, t.size[2]});
    }
  }
  for (int c = 0; c < options_.containers; ++c) {
    // Lines of sight sit at cell centres: a partial last column would hold objects no line of sight can reach.
    const double columns = kContainerSizes[static_cast<size_t>(c)][0] / options_.resolution;
    if (std::abs(columns - std::round(columns)) > 1e-6) {
      throw InputError(source, "generator.resolution",
                       "must divide every container width (e.g. 0.01, 0.02); it does not divide " +
                           std::to_string(kContainerSizes[static_cast<size_t>(c)][0]) + " m");
    }
    std::array<double, 3> interior = kContainerSizes[static_cast<size_t>(c)];
    interior[1] *= options_.depth_scale;
    containers_.push_back(ContainerGeometry{std::string("shelf-") + static_cast<char>('A' + c), interior,
                                            options_.resolution});
    const ContainerGeometry fine{containers_.back().name, containers_.back().interior, kFillResolution};
    fill_spaces_.push_back(std::make_unique<PackingSpace>(OccupancyGrid(fine.Cells(), kFillResolution), templates));
  }
  for (const ThemeSpec& spec : ThemeSpecs()) {
    Theme theme{spec.name, spec.probability, std::vector<double>(catalog_.size(), kBackgroundWeight)};
    for (const auto& [name, weight] : spec.weights) theme.mean[*catalog_.Find(name)] += weight;
    double total = 0.0;
    for (double w : theme.mean) total += w;
    for (double& w : theme.mean) w /= total;
    themes_.push_back(theme);
  }
  for (size_t t = 0; t < themes_.size(); ++t) {
    const std::vector<double>& next = themes_[(t + 1) % themes_.size()].mean;
    themes_[t].training_mean = themes_[t].mean;
    for (size_t k = 0; k < next.size(); ++k) {
      themes_[t].training_mean[k] = (1.0 - options_.training_shift) * themes_[t].mean[k] + options_.training_shift * next[k];
    }
  }
}

const std::vector<double>& KitchenDomainGenerator::ThemeMean(int theme, bool training) const {
  const Theme& t = themes_.at(static_cast<size_t>(theme));
  return training ? t.training_mean : t.mean;
}

std::vector<double> KitchenDomainGenerator::DrawComposition(Rng& rng, bool training) const {
  double u = rng.Uniform(), running = 0.0;
  const Theme* theme = &themes_.back();
  for (const Theme& t : themes_) {
    running += t.probability;
    if (u < running) {
      theme = &t;
      break;
    }
  }
  std::vector<double> theta(catalog_.size());
  double total = 0.0;
  const std::vector<double>& mean = training ? theme->training_mean : theme->mean;
  for (size_t k = 0; k < theta.size(); ++k) total += theta[k] = rng.Gamma(options_.concentration * mean[k]);
  for (double& t : theta) t /= total;
  return theta;
}

bool KitchenDomainGenerator::Fits(int type, int c) const {
  const auto& size = catalog_.type(static_cast<size_t>(type)).size;
  const auto& interior = containers_[static_cast<size_t>(c)].interior;
  const bool upright = size[0] <= interior[0] && size[1] <= interior[1];
  const bool turned = size[1] <= interior[0] && size[0] <= interior[1];
  return size[2] <= interior[2] && (upright || turned);
}

std::vector<DomainObject> KitchenDomainGenerator::Fill(int c, const std::vector<double>& theta, int forced_first,
                                                       bool brim, Rng& rng) const {
  const ContainerGeometry& geometry = containers_[static_cast<size_t>(c)];
  Packer packer(*fill_spaces_[static_cast<size_t>(c)]);
  const double floor_area = geometry.interior[0] * geometry.interior[1];
  // Filling stops at a random fill fraction or at the first type that does not fit. Filling "to the brim" (the
  // last resort for hiding a target) skips types that do not fit instead, up to kMaxMisses in a row, then packs
  // every type that still fits.
  const double fill = brim ? 1.0 : options_.min_fill + (options_.max_fill - options_.min_fill) * rng.Uniform();
  constexpr int kMaxMisses = 12;
  int misses = 0;
  double covered = 0.0;
  std::vector<DomainObject> objects;
  bool first = true;
  while (covered < fill * floor_area) {
    int type = 0;
    const bool forced = first && forced_first >= 0;
    if (forced) {
      type = forced_first;
    } else {
      const double u = rng.Uniform();
      double running = 0.0;
      type = static_cast<int>(theta.size()) - 1;
      for (size_t k = 0; k < theta.size(); ++k) {
        running += theta[k];
        if (u < running) {
          type = static_cast<int>(k);
          break;
        }
      }
    }
    first = false;
    const int gap = forced ? 0 : static_cast<int>(rng.Below(kGapCells + 1));
    Placement slot;
    if (!packer.TryPlace(type * (kGapCells + 1) + gap, &slot)) {
      if (brim && !forced && ++misses < kMaxMisses) continue;
      break;
    }
    misses = 0;
    objects.push_back(PlaceInSlot(type, c, slot, rng));
    covered += (objects.back().box.max[0] - objects.back().box.min[0]) * (objects.back().box.max[1] - objects.back().box.min[1]);
  }
  if (brim) {
    // To the brim: every type, most likely first, as many times as it still fits.
    std::vector<int> order(theta.size());
    for (size_t t = 0; t < order.size(); ++t) order[t] = static_cast<int>(t);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return theta[static_cast<size_t>(a)] > theta[static_cast<size_t>(b)]; });
    for (int type : order) {
      if (type == forced_first) continue;
      Placement slot;
      while (packer.TryPlace(type * (kGapCells + 1), &slot)) objects.push_back(PlaceInSlot(type, c, slot, rng));
    }
  }
  return objects;
}

DomainObject KitchenDomainGenerator::PlaceInSlot(int type, int c, const Placement& slot, Rng& rng) const {
  const auto& size = catalog_.type(static_cast<size_t>(type)).size;
  const double sx = slot.rotated ? size[1] : size[0], sy = slot.rotated ? size[0] : size[1];
  // The object stands at the left of its slot, at the back or the front of it at random (the slot is deeper than
  // the object by the random gap, or wider when the packer turned it).
  const double x0 = slot.i * kFillResolution;
  const double back = (slot.j + slot.fy) * kFillResolution;
  const double slack = std::max(0.0, slot.fy * kFillResolution - sy);
  const double y1 = back - (rng.Below(2) == 0 ? 0.0 : slack);
  return {type, c, Box3{{x0, y1 - sy, 0.0}, {x0 + sx, y1, size[2]}}};
}

std::vector<int> KitchenDomainGenerator::VisibleTargets(const std::vector<DomainObject>& objects, int c,
                                                        int target_type) const {
  const ContainerGeometry& geometry = containers_[static_cast<size_t>(c)];
  const std::array<int, 3> cells = geometry.Cells();
  std::vector<Box3> boxes;
  for (const DomainObject& o : objects) boxes.push_back(o.box);
  std::vector<int> visible;
  for (const RayHit& hit : CastFrontRays(FrontViewGrid{cells[0], geometry.resolution, geometry.interior[1]}, boxes)) {
    if (hit.box >= 0 && objects[static_cast<size_t>(hit.box)].type == target_type &&
        std::find(visible.begin(), visible.end(), hit.box) == visible.end()) {
      visible.push_back(hit.box);
    }
  }
  return visible;
}

void KitchenDomainGenerator::HideTargets(std::vector<DomainObject>& objects, int c, int target_type) const {
  // A target in the front layer would make the search trivial: it becomes the non-target type with the largest
  // footprint that fits in its place (so nothing can overlap); repeat, since a narrower object may uncover another.
  const double height = containers_[static_cast<size_t>(c)].interior[2];
  while (true) {
    const std::vector<int> visible = VisibleTargets(objects, c, target_type);
    if (visible.empty()) return;
    for (int index : visible) {
      DomainObject& o = objects[static_cast<size_t>(index)];
      const double w = o.box.max[0] - o.box.min[0], d = o.box.max[1] - o.box.min[1];
      int best = -1;
      double best_area = 0.0;
      for (size_t t = 0; t < catalog_.size(); ++t) {
        const auto& size = catalog_.type(t).size;
        if (static_cast<int>(t) == target_type || size[2] > height) continue;
        if (size[0] <= w + 1e-9 && size[1] <= d + 1e-9 && size[0] * size[1] > best_area) {
          best = static_cast<int>(t);
          best_area = size[0] * size[1];
        }
      }
      if (best < 0) {  // nothing fits in its place: take it out of the domain
        o.type = -1;
        continue;
      }
      const auto& size = catalog_.type(static_cast<size_t>(best)).size;
      o = {best, c, Box3{{o.box.min[0], o.box.max[1] - size[1], 0.0}, {o.box.min[0] + size[0], o.box.max[1], size[2]}}};
    }
    objects.erase(std::remove_if(objects.begin(), objects.end(), [](const DomainObject& o) { return o.type < 0; }),
                  objects.end());
  }
}

Domain KitchenDomainGenerator::Generate(uint64_t seed, uint64_t index, int target_type) const {
  Rng rng(MixSeeds(MixSeeds(seed, index), static_cast<uint64_t>(target_type) + 1));
  Domain domain;
  domain.containers = containers_;
  domain.target_type = target_type;
  std::vector<std::vector<double>> thetas;
  std::vector<std::vector<DomainObject>> contents;
  bool present = false;
  for (int c = 0; c < static_cast<int>(containers_.size()); ++c) {
    thetas.push_back(DrawComposition(rng));
    contents.push_back(Fill(c, thetas.back(), -1, false, rng));
    HideTargets(contents.back(), c, target_type);
    for (const DomainObject& o : contents.back()) present |= o.type == target_type;
  }
  // No hidden target anywhere: put one at the back of a container that likes the type (probability proportional
  // to its theta of the target, among containers it fits in), refilling until something hides it.
  // Refills use the usual random fill fraction, so the container that hides the target is full only as often as
  // hiding needs; after kMaxTries failures a container is filled to the brim, after 2 kMaxTries it is given up
  // (it may be too shallow to hide anything).
  constexpr int kMaxTries = 20;
  std::vector<int> failures(containers_.size(), 0);
  while (!present) {
    std::vector<double> weight(containers_.size(), 0.0);
    double total = 0.0;
    for (size_t c = 0; c < containers_.size(); ++c) {
      if (Fits(target_type, static_cast<int>(c)) && failures[c] < 2 * kMaxTries) {
        total += weight[c] = std::max(thetas[c][static_cast<size_t>(target_type)], 1e-12);
      }
    }
    if (total <= 0.0) break;
    const double u = rng.Uniform() * total;
    double running = 0.0;
    size_t chosen = weight.size();
    for (size_t c = 0; c < weight.size(); ++c) {
      if (weight[c] <= 0.0) continue;
      chosen = c;  // the last eligible one also absorbs rounding at the top end
      running += weight[c];
      if (u < running) break;
    }
    std::vector<DomainObject> refill =
        Fill(static_cast<int>(chosen), thetas[chosen], target_type, failures[chosen] >= kMaxTries, rng);
    if (!refill.empty() && refill.front().type == target_type &&
        VisibleTargets(refill, static_cast<int>(chosen), target_type).empty()) {
      contents[chosen] = std::move(refill);
      present = true;
    } else {
      ++failures[chosen];
    }
  }
  if (!present) {
    throw InputError(source_, "targets",
                     "target type '" + catalog_.type(static_cast<size_t>(target_type)).name +
                         "' cannot be hidden in any container");
  }
  for (const auto& objects : contents) domain.objects.insert(domain.objects.end(), objects.begin(), objects.end());
  return domain;
}

std::vector<TypeCounts> KitchenDomainGenerator::TrainingContainers(uint64_t seed, int count) const {
  Rng rng(MixSeeds(seed, 0x7472616E));  // "tran"
  std::vector<TypeCounts> training;
  while (static_cast<int>(training.size()) < count) {
    const int c = static_cast<int>(rng.Below(containers_.size()));
    const std::vector<DomainObject> objects = Fill(c, DrawComposition(rng, /*training=*/true), -1, false, rng);
    if (objects.empty()) continue;
    TypeCounts counts;
    for (const DomainObject& o : objects) counts[catalog_.type(static_cast<size_t>(o.type)).name] += 1.0;
    training.push_back(counts);
  }
  return training;
}

}  // namespace rummage
