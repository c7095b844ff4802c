#include "inference/prior_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::ExpectInputError;

const std::vector<std::string> kTypes = {"a", "b", "c"};

TEST(PriorFitTest, MatchesTheDocumentedFormulas) {
  const std::vector<TypeCounts> containers = {{{"a", 3}, {"b", 1}}, {{"b", 2}, {"c", 2}}, {{"a", 1}, {"c", 5}}};
  PriorFitOptions options;
  options.pseudo_count = 0.5;
  options.shrinkage_strength = 2.0;
  options.shrinkage_variance = 3.0;
  const CompositionPrior prior = FitPrior(kTypes, containers, options);
  // Hand computation: eta_k = log(n_k + 0.5) - log(n_c + 0.5).
  Eigen::MatrixXd eta(2, 3);
  eta << std::log(3.5 / 0.5), std::log(0.5 / 2.5), std::log(1.5 / 5.5),  //
      std::log(1.5 / 0.5), std::log(2.5 / 2.5), std::log(0.5 / 5.5);
  const Eigen::VectorXd mu = eta.rowwise().mean();
  const Eigen::MatrixXd centred = eta.colwise() - mu;
  const Eigen::MatrixXd sigma = (centred * centred.transpose() + 2.0 * 3.0 * Eigen::MatrixXd::Identity(2, 2)) / 5.0;
  EXPECT_TRUE(prior.mu().isApprox(mu, 1e-12));
  EXPECT_TRUE(prior.sigma().isApprox(sigma, 1e-12));
}

TEST(PriorFitTest, FewerContainersThanTypesStillPositiveDefinite) {
  std::vector<std::string> types;
  for (int i = 0; i < 9; ++i) types.push_back("t" + std::to_string(i));
  const std::vector<TypeCounts> containers = {{{"t0", 4}, {"t1", 2}}, {{"t5", 3}}};
  const CompositionPrior prior = FitPrior(types, containers, PriorFitOptions{});
  EXPECT_EQ(prior.dim(), 8);
  Eigen::LLT<Eigen::MatrixXd> llt(prior.sigma());
  EXPECT_EQ(llt.info(), Eigen::Success);
}

TEST(PriorFitTest, PureMaximumLikelihoodWithoutShrinkageRecoversTheGeneratingPrior) {
  // Many containers with many objects: the empirical log-ratios approach the generating eta, so the fit must
  // approach the generating mu and Sigma (pseudo-counts then matter little).
  Rng rng(11);
  const Eigen::Vector2d mu(0.5, -0.3);
  Eigen::Matrix2d sigma;
  sigma << 0.4, 0.25, 0.25, 0.5;
  const Eigen::Matrix2d l = sigma.llt().matrixL();
  std::vector<TypeCounts> containers;
  for (int c = 0; c < 4000; ++c) {
    const Eigen::Vector2d eta = mu + l * Eigen::Vector2d(rng.Normal(), rng.Normal());
    double theta[3];
    CompositionPrior::ThetaFromEta(eta.data(), 2, theta);
    TypeCounts counts;
    // Expected counts (large container), rounded: sampling noise small compared with Sigma.
    for (int k = 0; k < 3; ++k) counts[kTypes[static_cast<size_t>(k)]] = std::round(2000.0 * theta[k]);
    containers.push_back(counts);
  }
  PriorFitOptions options;
  options.shrinkage_strength = 0.0;
  const CompositionPrior prior = FitPrior(kTypes, containers, options);
  EXPECT_NEAR(prior.mu()[0], mu[0], 0.05);
  EXPECT_NEAR(prior.mu()[1], mu[1], 0.05);
  EXPECT_NEAR(prior.sigma()(0, 0), sigma(0, 0), 0.05);
  EXPECT_NEAR(prior.sigma()(0, 1), sigma(0, 1), 0.05);
  EXPECT_NEAR(prior.sigma()(1, 1), sigma(1, 1), 0.05);
}

TEST(PriorFitTest, MoreTrainingDataGivesTighterCorrelation) {
  // Shrinkage fades with n: the a-b correlation of the fit grows towards the data's.
  std::vector<TypeCounts> containers;
  for (int c = 0; c < 40; ++c) {
    if (c % 2 == 0) {
      containers.push_back({{"a", 5.0 + c % 3}, {"b", 5.0 + (c / 2) % 3}});
    } else {
      containers.push_back({{"c", 4}});
    }
  }
  auto correlation = [&](size_t n) {
    const std::vector<TypeCounts> subset(containers.begin(), containers.begin() + static_cast<long>(n));
    const CompositionPrior p = FitPrior(kTypes, subset, PriorFitOptions{});
    return p.sigma()(0, 1) / std::sqrt(p.sigma()(0, 0) * p.sigma()(1, 1));
  };
  EXPECT_LT(correlation(2), correlation(8));
  EXPECT_LT(correlation(8), correlation(40));
  EXPECT_GT(correlation(40), 0.9);
}

TEST(PriorFitTest, BadTrainingData) {
  const PriorFitOptions options;
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}}, options, "train.json"); }, {"train.json", "at least 2"});
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}, {{"zebra", 2}}}, options, "train.json"); },
                   {"train.json", "[1].zebra", "unknown object type"});
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}, {{"b", -2}}}, options, "train.json"); },
                   {"train.json", "[1].b", "non-negative"});
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}, {{"b", NAN}}}, options, "train.json"); },
                   {"train.json", "[1].b", "finite"});
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}, {{"b", 0}}}, options, "train.json"); },
                   {"train.json", "[1]", "no objects"});
  PriorFitOptions bad;
  bad.pseudo_count = 0.0;
  ExpectInputError([&] { FitPrior(kTypes, {{{"a", 1}}, {{"b", 1}}}, bad, "train.json"); }, {"pseudo_count"});
}

TEST(PriorFitTest, BadTrainingFile) {
  const std::string path = testing::WriteTempFile("train.json", R"([{"a": 1}, {"b": 1.5}])");
  ExpectInputError([&] { LoadTrainingContainers(path); }, {path, "[1].b", "integer"});
  const std::string not_list = testing::WriteTempFile("train2.json", R"({"a": 1})");
  ExpectInputError([&] { LoadTrainingContainers(not_list); }, {not_list, "expected an array"});
}

}  // namespace
}  // namespace rummage
