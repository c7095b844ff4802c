#include "inference/posterior_mode.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <cmath>
#include <vector>

namespace rummage {
namespace {

// Negative log posterior as a Ceres first-order function (Ceres minimises).
class NegativeLogPosterior final : public ceres::FirstOrderFunction {
 public:
  NegativeLogPosterior(const CompositionPrior& prior, const Eigen::VectorXd& counts)
      : prior_(prior), counts_(counts), eta_(prior.dim()), gradient_(prior.dim()) {}

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    eta_ = Eigen::Map<const Eigen::VectorXd>(parameters, prior_.dim());
    const double value = LogPosterior(prior_, counts_, eta_, gradient ? &gradient_ : nullptr);
    if (!std::isfinite(value)) return false;
    *cost = -value;
    if (gradient) Eigen::Map<Eigen::VectorXd>(gradient, prior_.dim()) = -gradient_;
    return true;
  }

  int NumParameters() const override { return prior_.dim(); }

 private:
  const CompositionPrior& prior_;
  const Eigen::VectorXd& counts_;
  mutable Eigen::VectorXd eta_;
  mutable Eigen::VectorXd gradient_;
};

}  // namespace

double LogPosterior(const CompositionPrior& prior, const Eigen::VectorXd& counts, const Eigen::VectorXd& eta,
                    Eigen::VectorXd* gradient) {
  const int d = prior.dim();
  Eigen::VectorXd theta(d + 1);
  CompositionPrior::ThetaFromEta(eta.data(), d, theta.data());
  const double total = counts.sum();
  // sum_k n_k log theta_k = n_{1:d} . eta - N log(1 + sum exp(eta)), written with log theta_T for stability.
  const double log_theta_reference = std::log(theta[d]);
  double value = total * log_theta_reference + counts.head(d).dot(eta);
  const Eigen::VectorXd centred = eta - prior.mu();
  const Eigen::VectorXd pulled = prior.precision() * centred;
  value -= 0.5 * centred.dot(pulled);
  if (gradient) *gradient = counts.head(d) - total * theta.head(d) - pulled;
  return value;
}

Eigen::MatrixXd NegativeHessian(const CompositionPrior& prior, const Eigen::VectorXd& counts, const Eigen::VectorXd& eta) {
  const int d = prior.dim();
  Eigen::VectorXd theta(d + 1);
  CompositionPrior::ThetaFromEta(eta.data(), d, theta.data());
  const Eigen::VectorXd free = theta.head(d);
  Eigen::MatrixXd h = -free * free.transpose();
  h.diagonal() += free;
  h *= counts.sum();
  h += prior.precision();
  return 0.5 * (h + h.transpose());
}

PosteriorMode FindPosteriorMode(const CompositionPrior& prior, const Eigen::VectorXd& counts,
                                const Eigen::VectorXd* warm_start) {
  PosteriorMode mode;
  // With no observations the posterior is the prior and its mode is mu, whatever the warm start.
  mode.eta = (warm_start && counts.sum() > 0.0) ? *warm_start : prior.mu();
  if (counts.sum() > 0.0) {
    ceres::GradientProblem problem(new NegativeLogPosterior(prior, counts));
    ceres::GradientProblemSolver::Options options;
    options.line_search_direction_type = ceres::LBFGS;
    options.max_num_iterations = 200;
    options.logging_type = ceres::SILENT;
    // The Metropolis-Hastings correction makes moderate precision enough: it corrects what the mode misses.
    options.gradient_tolerance = 1e-9;
    options.function_tolerance = 1e-12;
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(options, problem, mode.eta.data(), &summary);
    mode.iterations = static_cast<int>(summary.iterations.size());
  }
  mode.precision = NegativeHessian(prior, counts, mode.eta);
  return mode;
}

}  // namespace rummage
