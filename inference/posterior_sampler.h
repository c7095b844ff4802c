// Posterior over a container's composition given the types observed in it (paper Sec. III-A, after Hoff):
// Laplace approximation at the mode (found by Ceres), widened to a multivariate t, used as the proposal of an
// independence Metropolis-Hastings chain that corrects the approximation exactly.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/option_problem.h"
#include "core/random.h"
#include "inference/composition_prior.h"
#include "inference/posterior_mode.h"

namespace rummage {

struct PosteriorOptions {
  int num_samples = 1000;   // kept samples, >= 1
  int burn_in = 100;        // chain steps discarded before the first kept sample, >= 0
  int thin = 1;             // chain steps per kept sample, >= 1
  // Degrees of freedom of the multivariate-t proposal: heavy tails keep the importance weights bounded where the
  // Gaussian Laplace approximation is too narrow. Even integer in [2, 64] (the chi-square draw is then exact
  // and cheap: -2 log of a product of nu/2 uniforms).
  int proposal_dof = 4;
  double proposal_scale = 1.0;  // multiplies the Laplace covariance, in (0, 100]
  // Compute the effective sample size of the kept samples (O(samples x lags) work; search loops can skip it).
  bool compute_ess = true;

  // The first bad field, by its name here ("num_samples", "burn_in", "thin", "proposal_dof", "proposal_scale").
  std::optional<OptionProblem> Problem() const;
};

// Kept posterior samples of theta plus chain diagnostics.
struct PosteriorSamples {
  int num_types = 0;
  std::vector<double> theta;  // num_samples x num_types, row-major
  Eigen::VectorXd mode_eta;   // centre of the proposal (T-1)
  double acceptance_rate = 1.0;
  double ess = 0.0;           // smallest effective sample size over the theta coordinates (-1: not computed)
  bool exact_prior_draws = false;  // no observations: i.i.d. draws from the prior, no chain

  int num_samples() const { return num_types == 0 ? 0 : static_cast<int>(theta.size()) / num_types; }
  const double* sample(int i) const { return theta.data() + static_cast<size_t>(i) * num_types; }
  Eigen::VectorXd Mean() const;
  // Empirical quantile (linear interpolation) of theta_type, p in [0, 1].
  double Quantile(int type, double p) const;
  // The same for several levels at once, in their order: theta_type is copied once and each level selected in
  // linear time (std::nth_element), not sorted; a million samples take milliseconds, not a sort per level.
  std::vector<double> Quantiles(int type, const std::vector<double>& levels) const;
};

class PosteriorSampler {
 public:
  // Throws InputError("options", ...) if options are invalid.
  PosteriorSampler(const CompositionPrior& prior, const PosteriorOptions& options);

  // counts: T non-negative finite numbers, one per prior type (observed objects in the container).
  // warm_start: the mode for the previous counts, which speeds up the optimiser; does not change the result
  // beyond optimiser tolerance. Deterministic given rng's state.
  PosteriorSamples Sample(const Eigen::VectorXd& counts, Rng& rng, const Eigen::VectorXd* warm_start = nullptr) const;

  // The chain itself, for a given proposal centre and precision (exposed for benchmarks and tests).
  PosteriorSamples SampleWithProposal(const Eigen::VectorXd& counts, const PosteriorMode& mode, Rng& rng) const;

  const CompositionPrior& prior() const { return prior_; }
  const PosteriorOptions& options() const { return options_; }

 private:
  PosteriorSamples SamplePrior(Rng& rng) const;

  const CompositionPrior& prior_;
  PosteriorOptions options_;
  Eigen::MatrixXd prior_cholesky_inverse_;  // L^-1 for the Mahalanobis term, lower triangular
};

}  // namespace rummage
