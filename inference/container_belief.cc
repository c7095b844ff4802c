#include "inference/container_belief.h"

#include "core/error.h"

namespace rummage {

std::vector<std::array<double, 3>> TemplateSizes(const CompositionPrior& prior, const Catalog& catalog,
                                                 const std::string& source) {
  std::vector<std::array<double, 3>> sizes;
  for (size_t i = 0; i < prior.num_types(); ++i) {
    const auto index = catalog.Find(prior.types()[i]);
    if (!index) {
      throw InputError(source, "types[" + std::to_string(i) + "]",
                       "prior type '" + prior.types()[i] + "' is not in the object catalog");
    }
    sizes.push_back(catalog.type(*index).size);
  }
  return sizes;
}

ContainerBelief::ContainerBelief(const CompositionPrior& prior, std::vector<std::array<double, 3>> template_sizes,
                                 const ContainerGeometry& geometry, const PosteriorOptions& options)
    : prior_(prior),
      template_sizes_(std::move(template_sizes)),
      sampler_(prior, options),
      space_(geometry),
      counts_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(prior.num_types()))) {}

void ContainerBelief::AddObserved(int type, double count) {
  counts_[type] += count;
  posterior_.reset();
  estimate_.reset();
}

void ContainerBelief::MarkFree(const Box3& box) {
  space_.MarkFree(box);
  packing_.reset();
  grid_.reset();
  estimate_.reset();
}

void ContainerBelief::MarkOccupied(const Box3& box) {
  space_.MarkOccupied(box);
  packing_.reset();
  grid_.reset();
  estimate_.reset();
}

void ContainerBelief::MarkBoxes(const std::vector<Box3>& free, const std::vector<Box3>& occupied,
                                UnobservedSpace::BoxCells cells) {
  if (free.empty() && occupied.empty()) return;
  space_.MarkBoxes(free, occupied, cells);
  packing_.reset();
  grid_.reset();
  estimate_.reset();
}

void ContainerBelief::InsertPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                                       double max_range) {
  space_.InsertPointCloud(points, origin, max_range);
  packing_.reset();
  grid_.reset();
  estimate_.reset();
}

const PosteriorSamples& ContainerBelief::Posterior(Rng& rng) {
  if (!posterior_) {
    posterior_ = sampler_.Sample(counts_, rng, last_mode_ ? &*last_mode_ : nullptr);
    if (!posterior_->exact_prior_draws) last_mode_ = posterior_->mode_eta;
  }
  return *posterior_;
}

const PackingSpace& ContainerBelief::Packing() {
  if (!packing_) packing_ = std::make_unique<PackingSpace>(Grid(), template_sizes_);
  return *packing_;
}

const OccupancyGrid& ContainerBelief::Grid() {
  if (!grid_) grid_ = space_.ToGrid();
  return *grid_;
}

const ContentsEstimate& ContainerBelief::Estimate(Rng& rng, bool keep_configurations) {
  if (!estimate_ || (keep_configurations && !estimate_has_configurations_)) {
    const PosteriorSamples& samples = Posterior(rng);
    estimate_ = EstimateContents(samples, Packing(), rng, keep_configurations);
    estimate_has_configurations_ = keep_configurations;
  }
  return *estimate_;
}

}  // namespace rummage
