// Everything Rummage believes about one container: observed type counts, the unobserved-space map, and the
// cached posterior and Algorithm-1 estimate, recomputed only when an observation changed them.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/random.h"
#include "inference/catalog.h"
#include "inference/contents_estimate.h"
#include "inference/packing.h"
#include "inference/posterior_sampler.h"
#include "inference/unobserved_space.h"

namespace rummage {

// Bounding sizes of the prior's types, in the prior's order, looked up in the catalog.
// Throws InputError(source, "types[i]", ...) for a prior type the catalog does not know.
std::vector<std::array<double, 3>> TemplateSizes(const CompositionPrior& prior, const Catalog& catalog,
                                                 const std::string& source);

class ContainerBelief {
 public:
  // prior and options must outlive the belief; template_sizes in the prior's type order.
  ContainerBelief(const CompositionPrior& prior, std::vector<std::array<double, 3>> template_sizes,
                  const ContainerGeometry& geometry, const PosteriorOptions& options);

  // Objects of a type seen in this container (they are no longer part of the unobserved contents).
  void AddObserved(int type, double count = 1.0);
  void MarkFree(const Box3& box);
  void MarkOccupied(const Box3& box);
  void MarkBoxes(const std::vector<Box3>& free, const std::vector<Box3>& occupied,
                 UnobservedSpace::BoxCells cells = UnobservedSpace::BoxCells::kOverlapped);
  void InsertPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin, double max_range);

  const Eigen::VectorXd& counts() const { return counts_; }
  const UnobservedSpace& space() const { return space_; }
  const ContainerGeometry& geometry() const { return space_.geometry(); }

  // Posterior samples for the current counts; the mode of the previous call warm-starts the optimiser.
  const PosteriorSamples& Posterior(Rng& rng);
  // Algorithm 1 on the current posterior and map. Cached until the next observation changes either; the
  // reference is valid only until then.
  const ContentsEstimate& Estimate(Rng& rng, bool keep_configurations = false);
  // The estimate the last Estimate call left, or nullptr if an observation has changed the belief since (or none
  // was made): for readers that must not draw from a trial's generator.
  const ContentsEstimate* CachedEstimate() const { return estimate_ ? &*estimate_ : nullptr; }
  const PackingSpace& Packing();
  // The map as a dense grid (what Packing is built from), cached until the next observation changes the map.
  const OccupancyGrid& Grid();

 private:
  const CompositionPrior& prior_;
  std::vector<std::array<double, 3>> template_sizes_;
  PosteriorSampler sampler_;
  UnobservedSpace space_;
  Eigen::VectorXd counts_;
  std::optional<Eigen::VectorXd> last_mode_;
  std::optional<PosteriorSamples> posterior_;
  std::unique_ptr<PackingSpace> packing_;
  std::optional<OccupancyGrid> grid_;
  std::optional<ContentsEstimate> estimate_;
  bool estimate_has_configurations_ = false;
};

}  // namespace rummage
