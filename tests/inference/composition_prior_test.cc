#include "inference/composition_prior.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::ExpectInputError;
using testing::WriteTempFile;

TEST(CompositionPriorTest, ThetaIsSoftmaxWithReferenceZero) {
  const double eta[2] = {std::log(2.0), std::log(3.0)};
  double theta[3];
  CompositionPrior::ThetaFromEta(eta, 2, theta);
  EXPECT_NEAR(theta[0], 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(theta[1], 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(theta[2], 1.0 / 6.0, 1e-12);
}

TEST(CompositionPriorTest, ThetaIsStableForExtremeEta) {
  const double eta[3] = {800.0, -800.0, 799.0};
  double theta[4];
  CompositionPrior::ThetaFromEta(eta, 3, theta);
  double total = 0.0;
  for (double t : theta) {
    EXPECT_TRUE(std::isfinite(t));
    total += t;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(theta[0] / theta[2], std::exp(1.0), 1e-9);
}

TEST(CompositionPriorTest, JsonRoundTrip) {
  Rng rng(3);
  const CompositionPrior prior = testing::RandomPrior(5, rng);
  const CompositionPrior again = CompositionPrior::FromJson(prior.ToJson(), "<again>");
  EXPECT_EQ(again.types(), prior.types());
  EXPECT_TRUE(again.mu().isApprox(prior.mu(), 1e-15));
  EXPECT_TRUE(again.sigma().isApprox(prior.sigma(), 1e-15));
  EXPECT_TRUE((prior.precision() * prior.sigma()).isApprox(Eigen::MatrixXd::Identity(4, 4), 1e-10));
}

struct BadPrior {
  const char* name;
  const char* json;
  const char* field;
  const char* problem;
  friend void PrintTo(const BadPrior& c, std::ostream* os) { *os << c.name; }
};

class BadPriorTest : public ::testing::TestWithParam<BadPrior> {};

TEST_P(BadPriorTest, NamesFileAndField) {
  const std::string path = WriteTempFile("prior.json", GetParam().json);
  ExpectInputError([&] { CompositionPrior::Load(path); }, {path, GetParam().field, GetParam().problem});
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadPriorTest,
    ::testing::Values(
        BadPrior{"Singular", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,1],[1,1]]})", "sigma",
                 "not symmetric positive definite"},
        BadPrior{"Indefinite", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,2],[2,1]]})", "sigma",
                 "not symmetric positive definite"},
        BadPrior{"NearlySingular", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,0],[0,1e-16]]})", "sigma",
                 "not symmetric positive definite"},
        BadPrior{"Asymmetric", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,0.5],[0,1]]})", "sigma",
                 "not symmetric"},
        BadPrior{"Overflow", R"({"types":["a","b","c"],"mu":[0,1e400],"sigma":[[1,0],[0,1]]})", "",
                 "number overflow"},
        BadPrior{"WrongMuLength", R"({"types":["a","b","c"],"mu":[0],"sigma":[[1,0],[0,1]]})", "mu",
                 "expected 2 numbers"},
        BadPrior{"WrongSigmaRows", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,0]]})", "sigma",
                 "expected 2 rows"},
        BadPrior{"OneType", R"({"types":["a"],"mu":[],"sigma":[]})", "types", "at least 2"},
        BadPrior{"DuplicateType", R"({"types":["a","a","c"],"mu":[0,0],"sigma":[[1,0],[0,1]]})", "types[1]",
                 "duplicate"},
        BadPrior{"WrongReference", R"({"types":["a","b"],"reference_type":"a","mu":[0],"sigma":[[1]]})",
                 "reference_type", "last listed type"},
        BadPrior{"CommaInName", R"({"types":["a,b","c"],"mu":[0],"sigma":[[1]]})", "types[0]", "may not contain"},
        BadPrior{"MissingSigma", R"({"types":["a","b"],"mu":[0]})", "sigma", "missing field"},
        BadPrior{"StringInMu", R"({"types":["a","b"],"mu":["x"],"sigma":[[1]]})", "mu[0]", "expected a number"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace rummage
