#include "inference/composition_prior.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {

CompositionPrior CompositionPrior::Create(std::vector<std::string> types, Eigen::VectorXd mu, Eigen::MatrixXd sigma,
                                          const std::string& source) {
  if (types.size() < 2) throw InputError(source, "types", "expected at least 2 object types");
  for (size_t i = 0; i < types.size(); ++i) {
    if (types[i].empty()) throw InputError(source, "types[" + std::to_string(i) + "]", "empty type name");
    if (types[i].find_first_of(",= \t") != std::string::npos) {
      throw InputError(source, "types[" + std::to_string(i) + "]", "a type name may not contain ',', '=' or spaces");
    }
    for (size_t j = 0; j < i; ++j) {
      if (types[i] == types[j]) {
        throw InputError(source, "types[" + std::to_string(i) + "]", "duplicate object type '" + types[i] + "'");
      }
    }
  }
  const Eigen::Index d = static_cast<Eigen::Index>(types.size()) - 1;
  if (mu.size() != d) {
    throw InputError(source, "mu", "expected " + std::to_string(d) + " numbers (one per type but the last), got " +
                                       std::to_string(mu.size()));
  }
  if (sigma.rows() != d || sigma.cols() != d) {
    throw InputError(source, "sigma", "expected a " + std::to_string(d) + "x" + std::to_string(d) + " matrix, got " +
                                          std::to_string(sigma.rows()) + "x" + std::to_string(sigma.cols()));
  }
  if (!mu.allFinite()) throw InputError(source, "mu", "non-finite value");
  if (!sigma.allFinite()) throw InputError(source, "sigma", "non-finite value");
  // Log-ratio means and covariances beyond these make exp() overflow in the posterior: refuse them here.
  if (mu.cwiseAbs().maxCoeff() > kMaxMu) throw InputError(source, "mu", "values must lie in [-1e3, 1e3]");
  if (sigma.cwiseAbs().maxCoeff() > kMaxSigma) throw InputError(source, "sigma", "entries must lie in [-1e4, 1e4]");
  const double scale = std::max(1.0, sigma.cwiseAbs().maxCoeff());
  if ((sigma - sigma.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    throw InputError(source, "sigma", "matrix is not symmetric");
  }
  Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (sigma + sigma.transpose()));
  // A Cholesky that "succeeds" on a numerically singular matrix would make the precision explode: also bound the
  // condition number through the Cholesky diagonal.
  const bool factored = llt.info() == Eigen::Success;
  const Eigen::VectorXd diag = factored ? Eigen::VectorXd(llt.matrixL().toDenseMatrix().diagonal()) : Eigen::VectorXd();
  if (!factored || diag.minCoeff() <= 0.0 || diag.maxCoeff() / diag.minCoeff() > 1e7) {
    throw InputError(source, "sigma", "matrix is not symmetric positive definite (singular or indefinite covariance)");
  }
  CompositionPrior prior;
  prior.types_ = std::move(types);
  prior.mu_ = std::move(mu);
  prior.sigma_ = 0.5 * (sigma + sigma.transpose());
  prior.sigma_cholesky_ = llt.matrixL().toDenseMatrix();
  prior.precision_ = llt.solve(Eigen::MatrixXd::Identity(d, d));
  prior.precision_ = 0.5 * (prior.precision_ + prior.precision_.transpose()).eval();
  return prior;
}

CompositionPrior CompositionPrior::FromJson(const nlohmann::json& json, const std::string& source) {
  const JsonField root(json, source);
  root.ExpectOnlyKeys({"description", "types", "reference_type", "mu", "sigma", "fit"});
  const JsonField types_field = root["types"];
  types_field.ExpectArray();
  if (types_field.Size() > kMaxTypes) {
    types_field.Fail("more than " + std::to_string(kMaxTypes) + " object types (the covariance is types x types)");
  }
  std::vector<std::string> types;
  for (size_t i = 0; i < types_field.Size(); ++i) types.push_back(types_field[i].AsString());
  if (types.size() < 2) types_field.Fail("expected at least 2 object types");
  if (root.Has("reference_type") && root["reference_type"].AsString() != types.back()) {
    root["reference_type"].Fail("must name the last listed type '" + types.back() + "' (the log-ratio reference)");
  }
  const size_t d = types.size() - 1;
  const std::vector<double> mu = root["mu"].AsFiniteDoubles(d);
  const JsonField sigma_field = root["sigma"];
  sigma_field.ExpectArray();
  if (sigma_field.Size() != d) {
    sigma_field.Fail("expected " + std::to_string(d) + " rows, got " + std::to_string(sigma_field.Size()));
  }
  Eigen::MatrixXd sigma(d, d);
  for (size_t r = 0; r < d; ++r) {
    const std::vector<double> row = sigma_field[r].AsFiniteDoubles(d);
    for (size_t c = 0; c < d; ++c) sigma(r, c) = row[c];
  }
  return Create(std::move(types), Eigen::Map<const Eigen::VectorXd>(mu.data(), d), sigma, source);
}

CompositionPrior CompositionPrior::Load(const std::string& path) { return FromJson(ReadJsonFile(path), path); }

nlohmann::json CompositionPrior::ToJson() const {
  nlohmann::json sigma = nlohmann::json::array();
  for (Eigen::Index r = 0; r < sigma_.rows(); ++r) {
    sigma.push_back(std::vector<double>(sigma_.row(r).begin(), sigma_.row(r).end()));
  }
  return {{"types", types_},
          {"reference_type", types_.back()},
          {"mu", std::vector<double>(mu_.begin(), mu_.end())},
          {"sigma", sigma}};
}

std::optional<size_t> CompositionPrior::Find(const std::string& name) const {
  const auto it = std::find(types_.begin(), types_.end(), name);
  if (it == types_.end()) return std::nullopt;
  return static_cast<size_t>(it - types_.begin());
}

size_t CompositionPrior::IndexOf(const std::string& name, const std::string& source, const std::string& field) const {
  if (auto index = Find(name)) return *index;
  throw InputError(source, field, "unknown object type '" + name + "' (not in the prior)");
}

}  // namespace rummage
