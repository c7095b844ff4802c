// Mode and curvature of the logistic-normal posterior log p(eta | counts), the centre of the Laplace proposal.
#pragma once

#include <Eigen/Core>

#include "inference/composition_prior.h"

namespace rummage {

// log p(eta | n) up to a constant: sum_k n_k log theta_k - 1/2 (eta - mu)^T Sigma^-1 (eta - mu).
// counts has T entries; eta has T-1. gradient (optional, size T-1) receives d/d eta.
double LogPosterior(const CompositionPrior& prior, const Eigen::VectorXd& counts, const Eigen::VectorXd& eta,
                    Eigen::VectorXd* gradient = nullptr);

// Negative Hessian of LogPosterior at eta: N (diag theta - theta theta^T) + Sigma^-1 on the T-1 free coordinates.
Eigen::MatrixXd NegativeHessian(const CompositionPrior& prior, const Eigen::VectorXd& counts, const Eigen::VectorXd& eta);

struct PosteriorMode {
  Eigen::VectorXd eta;        // argmax of LogPosterior
  Eigen::MatrixXd precision;  // NegativeHessian at eta (symmetric positive definite)
  int iterations = 0;         // Ceres iterations used
};

// Maximises LogPosterior with Ceres' GradientProblemSolver (L-BFGS, analytic gradient), starting from
// warm_start when given (e.g. the previous mode after one more observation) and from mu otherwise.
// The posterior is strictly log-concave, so the optimum is unique.
PosteriorMode FindPosteriorMode(const CompositionPrior& prior, const Eigen::VectorXd& counts,
                                const Eigen::VectorXd* warm_start = nullptr);

}  // namespace rummage
