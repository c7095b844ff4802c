#include "inference/posterior_sampler.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/error.h"
#include "inference/mcmc_diagnostics.h"

namespace rummage {

std::optional<OptionProblem> PosteriorOptions::Problem() const {
  if (num_samples < 1) return OptionProblem{"num_samples", "num_samples must be at least 1"};
  if (burn_in < 0) return OptionProblem{"burn_in", "burn_in must be non-negative"};
  if (thin < 1) return OptionProblem{"thin", "thin must be at least 1"};
  if (proposal_dof < 2 || proposal_dof > 64 || proposal_dof % 2 != 0) {
    return OptionProblem{"proposal_dof", "proposal_dof must be an even integer in [2, 64]"};
  }
  if (!(proposal_scale > 0.0 && proposal_scale <= 100.0)) {
    return OptionProblem{"proposal_scale", "proposal_scale must be in (0, 100]"};
  }
  return std::nullopt;
}

Eigen::VectorXd PosteriorSamples::Mean() const {
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(num_types);
  const int n = num_samples();
  for (int i = 0; i < n; ++i) mean += Eigen::Map<const Eigen::VectorXd>(sample(i), num_types);
  return n > 0 ? Eigen::VectorXd(mean / n) : mean;
}

double PosteriorSamples::Quantile(int type, double p) const { return Quantiles(type, {p}).front(); }

std::vector<double> PosteriorSamples::Quantiles(int type, const std::vector<double>& levels) const {
  const int n = num_samples();
  std::vector<double> values(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) values[static_cast<size_t>(i)] = sample(i)[type];
  if (levels.empty()) return {};
  // The order statistics each level needs (its lower neighbour), distinct and ascending.
  std::vector<size_t> lower(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    lower[k] = static_cast<size_t>(std::floor(std::clamp(levels[k], 0.0, 1.0) * (n - 1)));
  }
  std::vector<size_t> ranks = lower;
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  // Multiselect: the middle rank first over the whole range, then each half's ranks within that half only.
  const auto select = [&](auto&& self, size_t first_rank, size_t last_rank, size_t from, size_t to) -> void {
    if (first_rank >= last_rank) return;
    const size_t middle = first_rank + (last_rank - first_rank) / 2;
    const auto begin = values.begin();
    std::nth_element(begin + static_cast<std::ptrdiff_t>(from), begin + static_cast<std::ptrdiff_t>(ranks[middle]),
                     begin + static_cast<std::ptrdiff_t>(to));
    self(self, first_rank, middle, from, ranks[middle]);
    self(self, middle + 1, last_rank, ranks[middle] + 1, to);
  };
  select(select, 0, ranks.size(), 0, values.size());
  std::vector<double> out(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    const double position = std::clamp(levels[k], 0.0, 1.0) * (n - 1);
    const double fraction = position - static_cast<double>(lower[k]);
    double next = values[lower[k]];
    if (fraction > 0.0 && lower[k] + 1 < values.size()) {
      // The next order statistic: the smallest of what lies between this rank and the next selected one (or the
      // end), since selection left everything beyond that no smaller.
      const auto after = std::upper_bound(ranks.begin(), ranks.end(), lower[k]);
      const size_t bound = after == ranks.end() ? values.size() : *after + 1;
      next = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lower[k] + 1),
                               values.begin() + static_cast<std::ptrdiff_t>(bound));
    }
    out[k] = values[lower[k]] * (1.0 - fraction) + next * fraction;
  }
  return out;
}

PosteriorSampler::PosteriorSampler(const CompositionPrior& prior, const PosteriorOptions& options)
    : prior_(prior), options_(options) {
  ThrowIfProblem(options_.Problem(), "posterior options");
  const int d = prior_.dim();
  prior_cholesky_inverse_ = prior_.sigma_cholesky().triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
}

namespace {

void CheckCounts(const Eigen::VectorXd& counts, size_t num_types) {
  if (counts.size() != static_cast<Eigen::Index>(num_types)) {
    throw InputError("observed", "", "expected " + std::to_string(num_types) + " counts, got " +
                                         std::to_string(counts.size()));
  }
  for (Eigen::Index i = 0; i < counts.size(); ++i) {
    if (!std::isfinite(counts[i]) || counts[i] < 0.0) {
      throw InputError("observed", "counts[" + std::to_string(i) + "]", "expected a non-negative finite count");
    }
  }
}

// Fills the kept-sample diagnostics that both samplers share: the smallest ESS over the types. Long chains (a
// million samples from `rummage posterior`) share the types out over the cores; the per-type values do not depend
// on how they were shared.
void FinishDiagnostics(PosteriorSamples& samples, bool compute_ess) {
  if (!compute_ess) {
    samples.ess = -1.0;
    return;
  }
  const int n = samples.num_samples(), types = samples.num_types;
  std::vector<double> per_type(static_cast<size_t>(types), static_cast<double>(n));
  const auto run = [&](int first, int step) {
    for (int k = first; k < types; k += step) {
      per_type[static_cast<size_t>(k)] = EffectiveSampleSize(samples.theta.data() + k, static_cast<size_t>(n),
                                                             static_cast<size_t>(types));
    }
  };
  constexpr int kSamplesPerThread = 100000;
  const int threads = std::clamp(std::min(static_cast<int>(std::thread::hardware_concurrency()), n / kSamplesPerThread),
                                 1, types);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t, threads);
  run(0, threads);
  for (std::thread& t : pool) t.join();
  samples.ess = std::min(static_cast<double>(n), *std::min_element(per_type.begin(), per_type.end()));
}

}  // namespace

PosteriorSamples PosteriorSampler::Sample(const Eigen::VectorXd& counts, Rng& rng,
                                          const Eigen::VectorXd* warm_start) const {
  CheckCounts(counts, prior_.num_types());
  if (counts.sum() == 0.0) return SamplePrior(rng);
  return SampleWithProposal(counts, FindPosteriorMode(prior_, counts, warm_start), rng);
}

PosteriorSamples PosteriorSampler::SamplePrior(Rng& rng) const {
  // With nothing observed the posterior is the prior: draw it exactly instead of running a chain.
  const int d = prior_.dim();
  const int T = d + 1;
  PosteriorSamples out;
  out.num_types = T;
  out.mode_eta = prior_.mu();
  out.exact_prior_draws = true;
  out.theta.resize(static_cast<size_t>(options_.num_samples) * T);
  const Eigen::MatrixXd& L = prior_.sigma_cholesky();
  std::vector<double> z(static_cast<size_t>(d)), eta(static_cast<size_t>(d));
  for (int s = 0; s < options_.num_samples; ++s) {
    for (int i = 0; i < d; ++i) z[static_cast<size_t>(i)] = rng.Normal();
    for (int i = 0; i < d; ++i) {
      double value = prior_.mu()[i];
      for (int j = 0; j <= i; ++j) value += L(i, j) * z[static_cast<size_t>(j)];
      eta[static_cast<size_t>(i)] = value;
    }
    CompositionPrior::ThetaFromEta(eta.data(), d, out.theta.data() + static_cast<size_t>(s) * T);
  }
  FinishDiagnostics(out, options_.compute_ess);
  return out;
}

PosteriorSamples PosteriorSampler::SampleWithProposal(const Eigen::VectorXd& counts, const PosteriorMode& mode,
                                                      Rng& rng) const {
  const int d = prior_.dim();
  const int T = d + 1;
  const double nu = options_.proposal_dof;
  const int half_nu = options_.proposal_dof / 2;
  const double total = counts.sum();

  // Proposal x = m + sqrt(nu / g) * A z with A A^T = scale * H^-1, H = L_H L_H^T, so A = sqrt(scale) * L_H^-T
  // (upper triangular). Its log density needs only delta = (x - m)^T (A A^T)^-1 (x - m) = (nu / g) |z|^2.
  Eigen::LLT<Eigen::MatrixXd> llt(mode.precision);
  if (llt.info() != Eigen::Success) throw InputError("posterior", "hessian", "not positive definite at the mode");
  const Eigen::MatrixXd factor =
      std::sqrt(options_.proposal_scale) *
      Eigen::MatrixXd(llt.matrixU().solve(Eigen::MatrixXd::Identity(d, d)));  // L_H^-T = U^-1, upper
  // Row-major copies for the inner loop.
  std::vector<double> a(static_cast<size_t>(d * d)), linv(static_cast<size_t>(d * d));
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < d; ++j) {
      a[static_cast<size_t>(i * d + j)] = factor(i, j);
      linv[static_cast<size_t>(i * d + j)] = prior_cholesky_inverse_(i, j);
    }
  }
  const std::vector<double> m(mode.eta.data(), mode.eta.data() + d);
  const std::vector<double> mu(prior_.mu().data(), prior_.mu().data() + d);
  const std::vector<double> n(counts.data(), counts.data() + d);

  std::vector<double> z(static_cast<size_t>(d)), x(static_cast<size_t>(d)), y(static_cast<size_t>(d));
  std::vector<double> theta_current(static_cast<size_t>(T)), theta_proposed(static_cast<size_t>(T));

  // log target - log proposal at x, with theta(x) left in theta_out.
  auto log_weight = [&](const double* state, double delta, double* theta_out) {
    double linear = 0.0;
    for (int i = 0; i < d; ++i) linear += n[static_cast<size_t>(i)] * state[i];
    const double log_normaliser = CompositionPrior::ThetaFromEta(state, d, theta_out);
    double mahalanobis = 0.0;
    for (int i = 0; i < d; ++i) {
      const double* row = linv.data() + static_cast<size_t>(i * d);
      double v = 0.0;
      for (int j = 0; j <= i; ++j) v += row[j] * (state[j] - mu[static_cast<size_t>(j)]);
      mahalanobis += v * v;
    }
    const double log_target = linear - total * log_normaliser - 0.5 * mahalanobis;
    const double log_proposal = -0.5 * (nu + d) * std::log1p(delta / nu);
    return log_target - log_proposal;
  };

  PosteriorSamples out;
  out.num_types = T;
  out.mode_eta = mode.eta;
  out.theta.reserve(static_cast<size_t>(options_.num_samples) * T);  // filled as kept, not zeroed first

  double current_weight = log_weight(m.data(), 0.0, theta_current.data());
  const long steps = static_cast<long>(options_.burn_in) + static_cast<long>(options_.num_samples) * options_.thin;
  long accepted = 0;
  for (long step = 1; step <= steps; ++step) {
    double norm2 = 0.0;
    for (int i = 0; i < d; ++i) {
      z[static_cast<size_t>(i)] = rng.Normal();
      norm2 += z[static_cast<size_t>(i)] * z[static_cast<size_t>(i)];
    }
    double uniform_product = 1.0;
    for (int k = 0; k < half_nu; ++k) uniform_product *= rng.UniformPositive();
    const double chi_square = -2.0 * std::log(uniform_product);
    const double radius = std::sqrt(nu / chi_square);
    for (int i = 0; i < d; ++i) {
      const double* row = a.data() + static_cast<size_t>(i * d);
      double v = 0.0;
      for (int j = i; j < d; ++j) v += row[j] * z[static_cast<size_t>(j)];
      x[static_cast<size_t>(i)] = m[static_cast<size_t>(i)] + radius * v;
    }
    const double delta = norm2 * nu / chi_square;
    const double proposed_weight = log_weight(x.data(), delta, theta_proposed.data());
    const double log_ratio = proposed_weight - current_weight;
    if (log_ratio >= 0.0 || std::log(rng.UniformPositive()) < log_ratio) {
      current_weight = proposed_weight;
      theta_current.swap(theta_proposed);
      ++accepted;
    }
    if (step > options_.burn_in && (step - options_.burn_in) % options_.thin == 0) {
      out.theta.insert(out.theta.end(), theta_current.begin(), theta_current.end());
    }
  }
  out.acceptance_rate = static_cast<double>(accepted) / static_cast<double>(steps);
  FinishDiagnostics(out, options_.compute_ess);
  return out;
}

}  // namespace rummage
