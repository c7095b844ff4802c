#include "inference/contents_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "inference/container_belief.h"
#include "inference/unobserved_space.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

constexpr double kSlot = 0.08;

// Room for exactly 5 x 3 = 15 equal objects.
ContainerGeometry FifteenSlots() { return ContainerGeometry{"fifteen", {5 * kSlot, 3 * kSlot, 0.12}, 0.01}; }

PosteriorSamples SamplesFor(const CompositionPrior& prior, const Eigen::VectorXd& counts, int n, uint64_t seed) {
  PosteriorOptions options;
  options.num_samples = n;
  Rng rng(seed);
  return PosteriorSampler(prior, options).Sample(counts, rng);
}

void ExpectMatchesCapacityFormula(const PosteriorSamples& samples, const ContentsEstimate& estimate, int capacity) {
  const int T = samples.num_types;
  for (int q = 0; q < T; ++q) {
    double expected = 0.0, variance = 0.0;
    for (int s = 0; s < samples.num_samples(); ++s) {
      const double p = 1.0 - std::pow(1.0 - samples.sample(s)[q], capacity);
      expected += p;
      variance += p * (1.0 - p);
    }
    expected /= samples.num_samples();
    const double se = std::sqrt(variance) / samples.num_samples();
    EXPECT_NEAR(estimate.p_in[static_cast<size_t>(q)], expected, 4.5 * se + 1e-9) << "type " << q;
  }
  EXPECT_DOUBLE_EQ(estimate.expected_hidden, capacity);
}

TEST(ContentsEstimateTest, EqualSizesInRoomForKMatchOneMinusOneMinusThetaToTheK) {
  Rng prior_rng(41);
  const CompositionPrior prior = testing::RandomPrior(4, prior_rng);
  const std::vector<std::array<double, 3>> sizes(4, {kSlot, kSlot, 0.10});
  const UnobservedSpace unobserved(FifteenSlots());
  const PackingSpace space(unobserved.ToGrid(), sizes);
  const PosteriorSamples samples = SamplesFor(prior, (Eigen::VectorXd(4) << 2, 0, 1, 0).finished(), 20000, 5);
  Rng rng(6);
  ExpectMatchesCapacityFormula(samples, EstimateContents(samples, space, rng), 15);
}

TEST(ContentsEstimateTest, PartlyObservedContainerLeavesTheRemainingCapacity) {
  Rng prior_rng(42);
  const CompositionPrior prior = testing::RandomPrior(3, prior_rng);
  const std::vector<std::array<double, 3>> sizes(3, {kSlot, kSlot, 0.10});
  UnobservedSpace unobserved(FifteenSlots());
  // The front row and two slots of the middle row have been seen: 15 - 5 - 2 = 8 slots remain unknown.
  unobserved.MarkFree(Box3{{0.0, 0.0, 0.0}, {5 * kSlot, kSlot, 0.12}});
  unobserved.MarkOccupied(Box3{{0.0, kSlot, 0.0}, {2 * kSlot, 2 * kSlot, 0.10}});
  const PackingSpace space(unobserved.ToGrid(), sizes);
  const PosteriorSamples samples = SamplesFor(prior, (Eigen::VectorXd(3) << 0, 2, 0).finished(), 20000, 7);
  Rng rng(8);
  ExpectMatchesCapacityFormula(samples, EstimateContents(samples, space, rng), 8);
}

TEST(ContentsEstimateTest, StopsAtTheFirstTypeThatDoesNotFitInsteadOfSkippingIt) {
  // Type 1 never fits. Stopping at it means type 0 is present only if drawn first: P = E[theta_0].
  // Skipping would make type 0 almost surely present.
  Rng prior_rng(43);
  const CompositionPrior prior = testing::RandomPrior(2, prior_rng);
  const std::vector<std::array<double, 3>> sizes = {{kSlot, kSlot, 0.10}, {1.0, 1.0, 1.0}};
  const UnobservedSpace unobserved(FifteenSlots());
  const PackingSpace space(unobserved.ToGrid(), sizes);
  const PosteriorSamples samples = SamplesFor(prior, Eigen::VectorXd::Zero(2), 20000, 9);
  Rng rng(10);
  const ContentsEstimate estimate = EstimateContents(samples, space, rng);
  const double mean0 = samples.Mean()[0];
  EXPECT_NEAR(estimate.p_in[0], mean0, 4.5 * std::sqrt(mean0 * (1 - mean0) / 20000));
  EXPECT_EQ(estimate.p_in[1], 0.0);
  // Objects packed = type-0 draws before the first type-1 draw, capped by the 15 slots: E = sum_k theta_0^k.
  double expected_hidden = 0.0;
  for (int s = 0; s < samples.num_samples(); ++s) {
    for (int k = 1; k <= 15; ++k) expected_hidden += std::pow(samples.sample(s)[0], k) / samples.num_samples();
  }
  EXPECT_NEAR(estimate.expected_hidden, expected_hidden, 0.2);
}

TEST(ContentsEstimateTest, FullyObservedContainerHidesNothing) {
  Rng prior_rng(44);
  const CompositionPrior prior = testing::RandomPrior(3, prior_rng);
  UnobservedSpace unobserved(FifteenSlots());
  unobserved.MarkFree(FifteenSlots().InteriorBox());
  const PackingSpace space(unobserved.ToGrid(), std::vector<std::array<double, 3>>(3, {0.01, 0.01, 0.01}));
  const PosteriorSamples samples = SamplesFor(prior, Eigen::VectorXd::Zero(3), 500, 1);
  Rng rng(2);
  const ContentsEstimate estimate = EstimateContents(samples, space, rng);
  for (double p : estimate.p_in) EXPECT_EQ(p, 0.0);
  EXPECT_EQ(estimate.expected_hidden, 0.0);
}

TEST(ContentsEstimateTest, KeptConfigurationsAgreeWithTheProbabilities) {
  Rng prior_rng(45);
  const CompositionPrior prior = testing::RandomPrior(3, prior_rng);
  const UnobservedSpace unobserved(FifteenSlots());
  const PackingSpace space(unobserved.ToGrid(), {{kSlot, kSlot, 0.1}, {0.16, 0.08, 0.1}, {0.05, 0.05, 0.05}});
  const PosteriorSamples samples = SamplesFor(prior, Eigen::VectorXd::Zero(3), 300, 3);
  Rng a(4), b(4);
  const ContentsEstimate with = EstimateContents(samples, space, a, true);
  const ContentsEstimate without = EstimateContents(samples, space, b, false);
  EXPECT_EQ(with.p_in, without.p_in);  // keeping configurations does not change the random stream
  ASSERT_EQ(with.configurations.size(), 300u);
  std::vector<double> fraction(3, 0.0);
  double objects = 0.0;
  for (const auto& configuration : with.configurations) {
    std::vector<bool> seen(3, false);
    for (const Placement& p : configuration) seen[static_cast<size_t>(p.type)] = true;
    for (int t = 0; t < 3; ++t) fraction[static_cast<size_t>(t)] += seen[static_cast<size_t>(t)] ? 1.0 / 300 : 0.0;
    objects += static_cast<double>(configuration.size()) / 300;
  }
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(fraction[static_cast<size_t>(t)], with.p_in[static_cast<size_t>(t)], 1e-12);
  EXPECT_NEAR(objects, with.expected_hidden, 1e-12);
}

TEST(ContainerBeliefTest, CachesUntilAnObservationChangesSomething) {
  Rng prior_rng(46);
  const CompositionPrior prior = testing::RandomPrior(3, prior_rng);
  PosteriorOptions options;
  options.num_samples = 400;
  ContainerBelief belief(prior, std::vector<std::array<double, 3>>(3, {kSlot, kSlot, 0.1}), FifteenSlots(), options);
  Rng rng(1);
  const std::vector<double> first = belief.Estimate(rng).p_in;
  EXPECT_EQ(belief.Estimate(rng).p_in, first);  // cached: no resampling
  belief.MarkFree(Box3{{0.0, 0.0, 0.0}, {5 * kSlot, 2 * kSlot, 0.12}});
  const ContentsEstimate after = belief.Estimate(rng);  // a copy: the next observation drops the cache
  EXPECT_DOUBLE_EQ(after.expected_hidden, 5.0);
  belief.AddObserved(0, 3);
  EXPECT_GT(belief.Estimate(rng).theta_mean[0], after.theta_mean[0]);
}

}  // namespace
}  // namespace rummage
