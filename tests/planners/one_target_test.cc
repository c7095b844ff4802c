// P(the one target is in c) against an independent estimate: enumerating every pattern of which containers hold a
// target, keeping those with exactly one, on random beliefs.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/random.h"
#include "planners/policy.h"

namespace rummage {
namespace {

// P(c alone holds a target | exactly one container does), by summing over the 2^C presence patterns.
std::vector<double> ByEnumeration(const std::vector<double>& p) {
  const size_t n = p.size();
  std::vector<double> alone(n, 0.0);
  double exactly_one = 0.0;
  for (unsigned pattern = 0; pattern < (1u << n); ++pattern) {
    double probability = 1.0;
    int holders = 0;
    for (size_t c = 0; c < n; ++c) {
      const bool holds = (pattern >> c) & 1u;
      probability *= holds ? p[c] : 1.0 - p[c];
      holders += holds ? 1 : 0;
    }
    if (holders != 1) continue;
    exactly_one += probability;
    for (size_t c = 0; c < n; ++c) alone[c] += ((pattern >> c) & 1u) ? probability : 0.0;
  }
  for (double& a : alone) a /= exactly_one;
  return alone;
}

TEST(OneTargetTest, EqualsEnumerationOverPresencePatternsAndSumsToOne) {
  Rng rng(27);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> p(1 + rng.Below(8));
    for (double& v : p) v = rng.Uniform() < 0.2 ? 0.0 : rng.Uniform() * 0.999;
    if (std::all_of(p.begin(), p.end(), [](double v) { return v == 0.0; })) p[0] = 0.5;
    const std::vector<double> q = ProbabilityOfTheOneTarget(p), expected = ByEnumeration(p);
    double sum = 0.0;
    for (size_t c = 0; c < p.size(); ++c) {
      EXPECT_NEAR(q[c], expected[c], 1e-9) << "trial " << trial << " container " << c;
      if (p[c] == 0.0) {
        EXPECT_EQ(q[c], 0.0);
      }
      sum += q[c];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "trial " << trial;
  }
}

TEST(OneTargetTest, SeenMeansCertainAndNothingAnywhereStaysNothing) {
  const std::vector<double> q = ProbabilityOfTheOneTarget({0.5, 0.25, 0.0});
  EXPECT_NEAR(q[0], 0.75, 1e-12);  // odds 1 and 1/3
  EXPECT_NEAR(q[1], 0.25, 1e-12);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_EQ(ProbabilityOfTheOneTarget({0.3, 1.0, 0.9}), (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(ProbabilityOfTheOneTarget({0.0, 0.0}), (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(ProbabilityOfTheOneTarget({}).empty());
  // Evidence against one container raises every other's share.
  const std::vector<double> before = ProbabilityOfTheOneTarget({0.6, 0.4, 0.2});
  const std::vector<double> after = ProbabilityOfTheOneTarget({0.2, 0.4, 0.2});
  EXPECT_GT(after[1], before[1]);
  EXPECT_GT(after[2], before[2]);
}

// P(target in c | some container holds one), by the same enumeration: the patterns with at least one holder.
std::vector<double> GivenSomeByEnumeration(const std::vector<double>& p) {
  const size_t n = p.size();
  std::vector<double> in(n, 0.0);
  double some = 0.0;
  for (unsigned pattern = 1; pattern < (1u << n); ++pattern) {
    double probability = 1.0;
    for (size_t c = 0; c < n; ++c) probability *= ((pattern >> c) & 1u) ? p[c] : 1.0 - p[c];
    some += probability;
    for (size_t c = 0; c < n; ++c) in[c] += ((pattern >> c) & 1u) ? probability : 0.0;
  }
  for (double& v : in) v /= some;
  return in;
}

TEST(OneTargetTest, GivenSomeTargetEqualsEnumerationAndSumsToAtLeastOne) {
  Rng rng(28);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> p(1 + rng.Below(8));
    for (double& v : p) v = rng.Uniform() < 0.2 ? 0.0 : rng.Uniform() * 0.999;
    if (std::all_of(p.begin(), p.end(), [](double v) { return v == 0.0; })) p[0] = 0.5;
    const std::vector<double> q = ProbabilityGivenSomeTarget(p), expected = GivenSomeByEnumeration(p);
    double sum = 0.0;
    for (size_t c = 0; c < p.size(); ++c) {
      EXPECT_NEAR(q[c], expected[c], 1e-9);
      EXPECT_LE(q[c], 1.0);
      EXPECT_GE(q[c], p[c] - 1e-12);  // knowing some target exists never lowers one container's chance
      sum += q[c];
    }
    EXPECT_GE(sum, 1.0 - 1e-9);
  }
  EXPECT_EQ(ProbabilityGivenSomeTarget({0.0, 0.0}), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(ProbabilityGivenSomeTarget({0.3, 1.0}), (std::vector<double>{0.3, 1.0}));
  EXPECT_TRUE(ProbabilityGivenSomeTarget({}).empty());
}

}  // namespace
}  // namespace rummage
