// P(the one target is in c) and P(target in c | some target) against an independent estimate: enumerating every
// pattern of which containers hold a target, keeping those with exactly one or at least one, on random beliefs.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/random.h"
#include "planners/policy.h"

namespace rummage {
namespace {

// P(c holds a target | the pattern of holders is one `keep` accepts), by summing over the 2^C presence patterns.
std::vector<double> ByEnumeration(const std::vector<double>& p, bool (*keep)(int holders)) {
  const size_t n = p.size();
  std::vector<double> in(n, 0.0);
  double kept = 0.0;
  for (unsigned pattern = 0; pattern < (1u << n); ++pattern) {
    double probability = 1.0;
    int holders = 0;
    for (size_t c = 0; c < n; ++c) {
      const bool holds = (pattern >> c) & 1u;
      probability *= holds ? p[c] : 1.0 - p[c];
      holders += holds ? 1 : 0;
    }
    if (!keep(holders)) continue;
    kept += probability;
    for (size_t c = 0; c < n; ++c) in[c] += ((pattern >> c) & 1u) ? probability : 0.0;
  }
  for (double& v : in) v /= kept;
  return in;
}
bool ExactlyOne(int holders) { return holders == 1; }
bool AtLeastOne(int holders) { return holders >= 1; }

// 1-8 containers, a fifth of them certainly empty, none certainly full, not all empty.
std::vector<double> RandomBelief(Rng& rng) {
  std::vector<double> p(1 + rng.Below(8));
  for (double& v : p) v = rng.Uniform() < 0.2 ? 0.0 : rng.Uniform() * 0.999;
  if (std::all_of(p.begin(), p.end(), [](double v) { return v == 0.0; })) p[0] = 0.5;
  return p;
}

TEST(OneTargetTest, EqualsEnumerationOverPresencePatternsAndSumsToOne) {
  Rng rng(27);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<double> p = RandomBelief(rng);
    const std::vector<double> q = ProbabilityOfTheOneTarget(p), expected = ByEnumeration(p, ExactlyOne);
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

TEST(OneTargetTest, GivenSomeTargetEqualsEnumerationAndSumsToAtLeastOne) {
  Rng rng(28);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<double> p = RandomBelief(rng);
    const std::vector<double> q = ProbabilityGivenSomeTarget(p), expected = ByEnumeration(p, AtLeastOne);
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
