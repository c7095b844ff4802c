#include "inference/prior_fit.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {

const OptionList<PriorFitOptions>& PriorFitOptions::Fields() {
  // Bounds far beyond any sensible value, but small enough that the fitted covariance stays representable.
  static const OptionList<PriorFitOptions> list =
      OptionList<PriorFitOptions>()
          .Number("pseudo_count", [](auto& o) -> auto& { return o.pseudo_count; }, Bounds::OpenClosed(0, 100), "",
                  "added to every type's count before normalising (0.5: Jeffreys)")
          .Number("shrinkage_strength", [](auto& o) -> auto& { return o.shrinkage_strength; },
                  Bounds::Closed(0, 1e6), "", "covariance shrinkage in pseudo-containers (0: maximum likelihood)")
          .Number("shrinkage_variance", [](auto& o) -> auto& { return o.shrinkage_variance; },
                  Bounds::OpenClosed(0, 1e4), "", "the variance shrinkage pulls each log-ratio towards");
  return list;
}

CompositionPrior FitPrior(const std::vector<std::string>& types, const std::vector<TypeCounts>& containers,
                          const PriorFitOptions& options, const std::string& source) {
  ThrowIfProblem(options.Problem(), source, "options.");
  if (types.size() < 2) throw InputError(source, "types", "expected at least 2 object types");
  if (containers.size() < 2) {
    throw InputError(source, "", "expected at least 2 training containers, got " + std::to_string(containers.size()));
  }
  const size_t T = types.size();
  const Eigen::Index d = static_cast<Eigen::Index>(T) - 1;
  const Eigen::Index n = static_cast<Eigen::Index>(containers.size());
  Eigen::MatrixXd eta(d, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const std::string where = "[" + std::to_string(c) + "]";
    std::vector<double> counts(T, 0.0);
    double total = 0.0;
    for (const auto& [name, count] : containers[static_cast<size_t>(c)]) {
      const auto it = std::find(types.begin(), types.end(), name);
      if (it == types.end()) throw InputError(source, where + "." + name, "unknown object type '" + name + "'");
      if (!std::isfinite(count) || count < 0.0) {
        throw InputError(source, where + "." + name, "expected a non-negative finite count");
      }
      counts[static_cast<size_t>(it - types.begin())] = count;
      total += count;
    }
    if (total <= 0.0) throw InputError(source, where, "training container holds no objects");
    const double log_reference = std::log(counts[T - 1] + options.pseudo_count);
    for (Eigen::Index k = 0; k < d; ++k) {
      eta(k, c) = std::log(counts[static_cast<size_t>(k)] + options.pseudo_count) - log_reference;
    }
  }
  const Eigen::VectorXd mu = eta.rowwise().mean();
  const Eigen::MatrixXd centred = eta.colwise() - mu;
  const Eigen::MatrixXd scatter = centred * centred.transpose();  // n * S_ml
  const double k = options.shrinkage_strength;
  const Eigen::MatrixXd sigma =
      (scatter + k * options.shrinkage_variance * Eigen::MatrixXd::Identity(d, d)) / (static_cast<double>(n) + k);
  return CompositionPrior::Create(types, mu, sigma, source);
}

std::vector<TypeCounts> LoadTrainingContainers(const std::string& path) {
  return TrainingContainersFromJson(ReadJsonFile(path), path);
}

std::vector<TypeCounts> TrainingContainersFromJson(const nlohmann::json& json, const std::string& path) {
  const JsonField root(json, path);
  root.ExpectArray();
  if (root.Size() > kMaxTrainingContainers) {
    root.Fail("more than " + std::to_string(kMaxTrainingContainers) + " training containers");
  }
  std::vector<TypeCounts> containers;
  for (size_t i = 0; i < root.Size(); ++i) {
    const JsonField entry = root[i];
    entry.ExpectObject();
    TypeCounts counts;
    for (const auto& [name, value] : entry.value().items()) {
      counts[name] = static_cast<double>(entry[name].AsNonNegativeInt());
    }
    containers.push_back(std::move(counts));
  }
  return containers;
}

}  // namespace rummage
