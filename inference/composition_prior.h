// Logistic-normal prior over a container's composition theta (paper Sec. III-A).
//
// Additive log-ratio coordinates: eta has T-1 free entries, the last listed type is the reference with
// eta_T = 0, and theta = softmax([eta, 0]). eta ~ N(mu, Sigma).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "inference/limits.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace rummage {

class CompositionPrior {
 public:
  // Documented limits (docs/formats.md): beyond them a prior file is refused.
  static constexpr size_t kMaxTypes = kMaxObjectTypes;  // inference/limits.h
  static constexpr double kMaxMu = 1e3, kMaxSigma = 1e4;
  // Validates sizes, finiteness, symmetry and positive definiteness; throws InputError(source, field, ...).
  static CompositionPrior Create(std::vector<std::string> types, Eigen::VectorXd mu, Eigen::MatrixXd sigma,
                                 const std::string& source = "<prior>");
  static CompositionPrior FromJson(const nlohmann::json& json, const std::string& source);
  static CompositionPrior Load(const std::string& path);
  nlohmann::json ToJson() const;

  const std::vector<std::string>& types() const { return types_; }
  size_t num_types() const { return types_.size(); }  // T
  int dim() const { return static_cast<int>(mu_.size()); }  // T - 1
  std::optional<size_t> Find(const std::string& name) const;
  // Throws InputError(source, field, "unknown object type") when absent.
  size_t IndexOf(const std::string& name, const std::string& source, const std::string& field) const;

  const Eigen::VectorXd& mu() const { return mu_; }
  const Eigen::MatrixXd& sigma() const { return sigma_; }
  const Eigen::MatrixXd& precision() const { return precision_; }
  // Lower-triangular L with L L^T = Sigma.
  const Eigen::MatrixXd& sigma_cholesky() const { return sigma_cholesky_; }

  // theta = softmax([eta, 0]) written into theta (size T); numerically stable for large |eta|. Returns the log
  // normaliser log(1 + sum_i exp(eta_i)), which the posterior's log density needs too. Inline: the sampler calls it
  // at every Metropolis-Hastings step.
  static double ThetaFromEta(const double* eta, int dim, double* theta) {
    double max_eta = 0.0;  // the reference entry
    for (int i = 0; i < dim; ++i) max_eta = std::max(max_eta, eta[i]);
    double total = std::exp(-max_eta);
    theta[dim] = total;
    for (int i = 0; i < dim; ++i) {
      theta[i] = std::exp(eta[i] - max_eta);
      total += theta[i];
    }
    const double inv = 1.0 / total;
    for (int i = 0; i <= dim; ++i) theta[i] *= inv;
    return max_eta + std::log(total);
  }

 private:
  std::vector<std::string> types_;
  Eigen::VectorXd mu_;
  Eigen::MatrixXd sigma_;
  Eigen::MatrixXd precision_;
  Eigen::MatrixXd sigma_cholesky_;
};

}  // namespace rummage
