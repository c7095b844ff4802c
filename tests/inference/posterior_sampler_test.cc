#include "inference/posterior_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "inference/mcmc_diagnostics.h"
#include "inference/posterior_mode.h"
#include "inference/prior_fit.h"
#include "inference/catalog.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

// Posterior mean of theta by self-normalised importance sampling with prior draws as the proposal: weights are the
// multinomial likelihood prod theta_k^n_k. Completely independent of the Laplace / MH machinery.
struct IsEstimate {
  Eigen::VectorXd mean, standard_error;
};

IsEstimate ImportanceSamplingMean(const CompositionPrior& prior, const Eigen::VectorXd& counts, int draws, Rng& rng) {
  const int d = prior.dim(), T = d + 1;
  std::vector<double> log_w(static_cast<size_t>(draws));
  Eigen::MatrixXd thetas(T, draws);
  Eigen::VectorXd z(d);
  for (int s = 0; s < draws; ++s) {
    for (int i = 0; i < d; ++i) z[i] = rng.Normal();
    const Eigen::VectorXd eta = prior.mu() + prior.sigma_cholesky() * z;
    CompositionPrior::ThetaFromEta(eta.data(), d, thetas.col(s).data());
    double lw = 0.0;
    for (int k = 0; k < T; ++k) lw += counts[k] * std::log(thetas(k, s));
    log_w[static_cast<size_t>(s)] = lw;
  }
  const double max_lw = *std::max_element(log_w.begin(), log_w.end());
  Eigen::VectorXd w(draws);
  for (int s = 0; s < draws; ++s) w[s] = std::exp(log_w[static_cast<size_t>(s)] - max_lw);
  w /= w.sum();
  IsEstimate out;
  out.mean = thetas * w;
  out.standard_error = Eigen::VectorXd(T);
  for (int k = 0; k < T; ++k) {
    const Eigen::ArrayXd dev = thetas.row(k).transpose().array() - out.mean[k];
    out.standard_error[k] = std::sqrt((w.array().square() * dev.square()).sum());
  }
  return out;
}

struct Case {
  const char* name;
  int types;
  uint64_t prior_seed;
  std::vector<double> counts;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
};

class PosteriorMeanTest : public ::testing::TestWithParam<Case> {};

TEST_P(PosteriorMeanTest, MatchesIndependentImportanceSampling) {
  const Case& c = GetParam();
  Rng prior_rng(c.prior_seed);
  const CompositionPrior prior = testing::RandomPrior(c.types, prior_rng);
  const Eigen::VectorXd counts = Eigen::Map<const Eigen::VectorXd>(c.counts.data(), c.types);
  PosteriorOptions options;
  options.num_samples = 40000;
  const PosteriorSampler sampler(prior, options);
  Rng rng(17);
  const PosteriorSamples samples = sampler.Sample(counts, rng);
  const Eigen::VectorXd mcmc_mean = samples.Mean();
  Rng is_rng(23);
  const IsEstimate is = ImportanceSamplingMean(prior, counts, 400000, is_rng);
  for (int k = 0; k < c.types; ++k) {
    const size_t n = static_cast<size_t>(samples.num_samples());
    const double ess = EffectiveSampleSize(samples.theta.data() + k, n, static_cast<size_t>(c.types));
    double variance = 0.0;
    for (size_t s = 0; s < n; ++s) variance += std::pow(samples.sample(static_cast<int>(s))[k] - mcmc_mean[k], 2);
    variance /= static_cast<double>(n);
    const double mcmc_error = std::sqrt(variance / ess);
    const double tolerance = 4.5 * std::hypot(mcmc_error, is.standard_error[k]);
    EXPECT_NEAR(mcmc_mean[k], is.mean[k], tolerance) << "type " << k << " (mcmc se " << mcmc_error << ", is se "
                                                     << is.standard_error[k] << ")";
  }
  EXPECT_GT(samples.acceptance_rate, 0.5);
}

INSTANTIATE_TEST_SUITE_P(
    Priors, PosteriorMeanTest,
    ::testing::Values(Case{"ThreeTypesFewCounts", 3, 1, {2, 0, 1}}, Case{"ThreeTypesSkewed", 3, 2, {0, 6, 0}},
                      Case{"FiveTypes", 5, 3, {1, 0, 3, 0, 1}}, Case{"NineTypesOneSeen", 9, 4, {0, 0, 0, 1, 0, 0, 0, 0, 0}},
                      Case{"NineTypesSeveralSeen", 9, 5, {2, 1, 0, 0, 3, 0, 0, 1, 0}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(PosteriorSamplerTest, NoObservationsReproducesThePriorExactly) {
  Rng prior_rng(8);
  const CompositionPrior prior = testing::RandomPrior(5, prior_rng);
  PosteriorOptions options;
  options.num_samples = 50000;
  const PosteriorSampler sampler(prior, options);
  Rng rng(9);
  const PosteriorSamples samples = sampler.Sample(Eigen::VectorXd::Zero(5), rng);
  EXPECT_TRUE(samples.exact_prior_draws);
  EXPECT_EQ(samples.acceptance_rate, 1.0);
  // Back to log-ratio coordinates: the sample moments must match mu and Sigma.
  const int n = samples.num_samples();
  Eigen::MatrixXd eta(4, n);
  for (int s = 0; s < n; ++s) {
    for (int k = 0; k < 4; ++k) eta(k, s) = std::log(samples.sample(s)[k] / samples.sample(s)[4]);
  }
  const Eigen::VectorXd mean = eta.rowwise().mean();
  const Eigen::MatrixXd centred = eta.colwise() - mean;
  const Eigen::MatrixXd cov = centred * centred.transpose() / (n - 1);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(mean[i], prior.mu()[i], 4.0 * std::sqrt(prior.sigma()(i, i) / n));
    for (int j = 0; j < 4; ++j) {
      const double se = std::sqrt((prior.sigma()(i, i) * prior.sigma()(j, j) + prior.sigma()(i, j) * prior.sigma()(i, j)) / n);
      EXPECT_NEAR(cov(i, j), prior.sigma()(i, j), 4.0 * se) << i << "," << j;
    }
  }
}

TEST(PosteriorSamplerTest, AcceptanceAboveHalfOnTypicalKitchenPosteriors) {
  const Catalog catalog = Catalog::Load(testing::SourcePath("models/objects/catalog.json"));
  std::vector<std::string> types;
  for (const auto& t : catalog.types()) types.push_back(t.name);
  const CompositionPrior prior = FitPrior(
      types, LoadTrainingContainers(testing::SourcePath("models/training/kitchen-example.json")), PriorFitOptions{});
  const PosteriorSampler sampler(prior, PosteriorOptions{});
  const std::vector<std::vector<double>> observations = {
      {1, 0, 0, 0, 0, 0, 0, 0, 0}, {3, 1, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 5, 2, 1, 0, 0},
      {0, 0, 1, 0, 0, 0, 0, 2, 1}, {6, 4, 1, 1, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 12, 0, 0, 0},
      {2, 2, 2, 2, 2, 2, 2, 2, 2}};
  for (const auto& counts : observations) {
    Rng rng(4);
    const PosteriorSamples samples = sampler.Sample(Eigen::Map<const Eigen::VectorXd>(counts.data(), 9), rng);
    EXPECT_GT(samples.acceptance_rate, 0.5) << Eigen::Map<const Eigen::RowVectorXd>(counts.data(), 9);
    EXPECT_GT(samples.ess, 200.0);
  }
}

TEST(PosteriorSamplerTest, SameSeedSameSamplesDifferentSeedDifferent) {
  Rng prior_rng(12);
  const CompositionPrior prior = testing::RandomPrior(6, prior_rng);
  const PosteriorSampler sampler(prior, PosteriorOptions{});
  const Eigen::VectorXd counts = (Eigen::VectorXd(6) << 1, 2, 0, 0, 4, 1).finished();
  Rng a(99), b(99), c(100);
  const PosteriorSamples sa = sampler.Sample(counts, a);
  const PosteriorSamples sb = sampler.Sample(counts, b);
  const PosteriorSamples sc = sampler.Sample(counts, c);
  EXPECT_EQ(sa.theta, sb.theta);
  EXPECT_EQ(sa.acceptance_rate, sb.acceptance_rate);
  EXPECT_NE(sa.theta, sc.theta);
}

TEST(PosteriorSamplerTest, BurnInAndThinningKeepTheRequestedNumber) {
  Rng prior_rng(13);
  const CompositionPrior prior = testing::RandomPrior(4, prior_rng);
  PosteriorOptions options;
  options.num_samples = 123;
  options.burn_in = 50;
  options.thin = 3;
  const PosteriorSampler sampler(prior, options);
  Rng rng(1);
  const PosteriorSamples samples = sampler.Sample((Eigen::VectorXd(4) << 1, 0, 2, 0).finished(), rng);
  EXPECT_EQ(samples.num_samples(), 123);
  for (int s = 0; s < samples.num_samples(); ++s) {
    double total = 0.0;
    for (int k = 0; k < 4; ++k) total += samples.sample(s)[k];
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
}

TEST(PosteriorModeTest, GradientVanishesAndHessianMatchesFiniteDifferences) {
  Rng prior_rng(14);
  const CompositionPrior prior = testing::RandomPrior(7, prior_rng);
  const Eigen::VectorXd counts = (Eigen::VectorXd(7) << 3, 0, 1, 7, 0, 2, 1).finished();
  const PosteriorMode mode = FindPosteriorMode(prior, counts);
  Eigen::VectorXd gradient;
  LogPosterior(prior, counts, mode.eta, &gradient);
  EXPECT_LT(gradient.norm(), 1e-6);
  const double h = 1e-5;
  for (int i = 0; i < prior.dim(); ++i) {
    Eigen::VectorXd plus = mode.eta, minus = mode.eta, g_plus, g_minus;
    plus[i] += h;
    minus[i] -= h;
    LogPosterior(prior, counts, plus, &g_plus);
    LogPosterior(prior, counts, minus, &g_minus);
    const Eigen::VectorXd column = -(g_plus - g_minus) / (2 * h);
    EXPECT_TRUE(column.isApprox(mode.precision.col(i), 1e-5)) << "column " << i;
  }
  // A warm start from a nearby mode converges to the same point.
  const Eigen::VectorXd more = counts + Eigen::VectorXd::Unit(7, 0);
  const PosteriorMode cold = FindPosteriorMode(prior, more);
  const PosteriorMode warm = FindPosteriorMode(prior, more, &mode.eta);
  EXPECT_LT((cold.eta - warm.eta).norm(), 1e-5);
}

// Quantiles by selection equal those of a full sort, for any levels in any order, repeated or at the ends, over
// random samples with ties.
TEST(PosteriorSamplerTest, QuantilesBySelectionEqualASortsOverRandomInputs) {
  Rng rng(77);
  for (int round = 0; round < 200; ++round) {
    PosteriorSamples samples;
    samples.num_types = 1 + static_cast<int>(rng.Below(4));
    const int n = 1 + static_cast<int>(rng.Below(round < 100 ? 12 : 3000));
    const bool ties = rng.Below(2) == 0;
    for (int i = 0; i < n * samples.num_types; ++i) {
      samples.theta.push_back(ties ? static_cast<double>(rng.Below(5)) : rng.Uniform());
    }
    std::vector<double> levels;
    const int count = 1 + static_cast<int>(rng.Below(6));
    for (int k = 0; k < count; ++k) {
      const uint64_t kind = rng.Below(4);
      levels.push_back(kind == 0 ? 0.0 : kind == 1 ? 1.0 : kind == 2 ? 0.5 : rng.Uniform());
    }
    for (int t = 0; t < samples.num_types; ++t) {
      std::vector<double> sorted;
      for (int i = 0; i < n; ++i) sorted.push_back(samples.sample(i)[t]);
      std::sort(sorted.begin(), sorted.end());
      const std::vector<double> got = samples.Quantiles(t, levels);
      ASSERT_EQ(got.size(), levels.size());
      for (size_t k = 0; k < levels.size(); ++k) {
        const double position = levels[k] * (n - 1);
        const size_t lower = static_cast<size_t>(std::floor(position));
        const size_t upper = std::min(lower + 1, sorted.size() - 1);
        const double fraction = position - static_cast<double>(lower);
        const double expected = sorted[lower] * (1.0 - fraction) + sorted[upper] * fraction;
        EXPECT_DOUBLE_EQ(got[k], expected) << "round " << round << " level " << levels[k] << " n " << n;
        EXPECT_DOUBLE_EQ(samples.Quantile(t, levels[k]), expected);
      }
    }
  }
}

TEST(PosteriorSamplerTest, RejectsBadOptionsAndCounts) {
  Rng prior_rng(15);
  const CompositionPrior prior = testing::RandomPrior(3, prior_rng);
  PosteriorOptions options;
  options.proposal_dof = 3;
  testing::ExpectInputError([&] { PosteriorSampler(prior, options); }, {"proposal_dof"});
  options = PosteriorOptions{};
  options.num_samples = 0;
  testing::ExpectInputError([&] { PosteriorSampler(prior, options); }, {"num_samples"});
  const PosteriorSampler sampler(prior, PosteriorOptions{});
  Rng rng(1);
  testing::ExpectInputError([&] { sampler.Sample(Eigen::VectorXd::Zero(2), rng); }, {"expected 3 counts"});
  testing::ExpectInputError([&] { sampler.Sample((Eigen::VectorXd(3) << 1, -1, 0).finished(), rng); },
                            {"counts[1]"});
}

}  // namespace
}  // namespace rummage
