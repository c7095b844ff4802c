// Maximum-likelihood fit of the logistic-normal prior from fully observed training containers (paper Sec. III-A).
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "core/options.h"
#include "inference/composition_prior.h"

namespace rummage {

// One training container: type name -> number of objects of that type.
using TypeCounts = std::map<std::string, double>;

struct PriorFitOptions {
  // Added to every type's count before normalising, so that absent types get a finite log-ratio:
  // theta_k = (n_k + pseudo_count) / (N + T * pseudo_count). Range (0, inf); 0.5 is Jeffreys' choice.
  double pseudo_count = 0.5;
  // Covariance shrinkage: Sigma = (n * S_ml + shrinkage_strength * shrinkage_variance * I) / (n + shrinkage_strength),
  // where n is the number of training containers and S_ml the maximum-likelihood covariance of their eta.
  // This is the posterior mode under an inverse-Wishart-style prior worth shrinkage_strength pseudo-containers;
  // it keeps Sigma positive definite when there are fewer containers than types, and its pull fades as n grows,
  // so more training data gives a stronger (more concentrated, more correlated) prior. Range [0, inf); 0 is pure ML.
  double shrinkage_strength = 1.0;
  // Variance (in squared log-ratio units) that shrinkage pulls each coordinate towards. Range (0, inf).
  double shrinkage_variance = 4.0;

  // A suite's "prior_fit" block, each key named once.
  static const OptionList<PriorFitOptions>& Fields();
  std::optional<OptionProblem> Problem() const { return Fields().Problem(*this); }
};

// types: the universe in order (last = reference). Throws InputError(source, field, ...) on fewer than two
// containers, unknown types, negative or non-finite counts, an empty container, or a singular result.
CompositionPrior FitPrior(const std::vector<std::string>& types, const std::vector<TypeCounts>& containers,
                          const PriorFitOptions& options, const std::string& source = "<training>");

// Reads a training file: a JSON list of {type: count} objects. Throws InputError naming the file and field.
std::vector<TypeCounts> LoadTrainingContainers(const std::string& path);
// The same for parsed JSON; path names it in errors. At most kMaxTrainingContainers entries.
constexpr size_t kMaxTrainingContainers = 1000000;
std::vector<TypeCounts> TrainingContainersFromJson(const nlohmann::json& json, const std::string& path);

}  // namespace rummage
