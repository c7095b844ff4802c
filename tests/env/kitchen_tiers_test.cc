// The generator settings of the harder tiers (docs/tiers.md) do what the documentation says: depth_scale deepens
// every container and min_fill/max_fill fill them fuller (the dense tier); training_shift moves each theme of the
// training containers towards the next theme by the stated fraction, and the training containers' pooled type
// frequencies move with it, while the test domains stay the same (the misspecified tier).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "env/kitchen_domains.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

const auto Type = testing::KitchenType;

double FloorCovered(const Domain& domain, int c) {
  double area = 0;
  for (int id : domain.ObjectsIn(c)) {
    const Box3& b = domain.objects[static_cast<size_t>(id)].box;
    area += (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]);
  }
  const auto& interior = domain.containers[static_cast<size_t>(c)].interior;
  return area / (interior[0] * interior[1]);
}

TEST(KitchenTiersTest, TheDenseSettingDeepensEveryContainerAndFillsItFuller) {
  const Catalog& catalog = testing::KitchenCatalog();
  KitchenDomainOptions dense;
  dense.depth_scale = 1.5;
  dense.min_fill = 0.5;
  dense.max_fill = 0.9;
  const KitchenDomainGenerator normal(catalog, KitchenDomainOptions{}, "test"), deep(catalog, dense, "test");
  for (size_t c = 0; c < normal.containers().size(); ++c) {
    EXPECT_NEAR(deep.containers()[c].interior[1], 1.5 * normal.containers()[c].interior[1], 1e-12);
    EXPECT_EQ(deep.containers()[c].interior[0], normal.containers()[c].interior[0]);
  }
  double normal_fill = 0, dense_fill = 0, normal_objects = 0, dense_objects = 0;
  const int domains = 60;
  for (int d = 0; d < domains; ++d) {
    const Domain a = normal.Generate(3, static_cast<uint64_t>(d), Type("cup"));
    const Domain b = deep.Generate(3, static_cast<uint64_t>(d), Type("cup"));
    for (int c = 0; c < 10; ++c) {
      normal_fill += FloorCovered(a, c) / (10.0 * domains);
      dense_fill += FloorCovered(b, c) / (10.0 * domains);
    }
    normal_objects += static_cast<double>(a.objects.size()) / domains;
    dense_objects += static_cast<double>(b.objects.size()) / domains;
  }
  RecordProperty("normal_fill", std::to_string(normal_fill));
  RecordProperty("dense_fill", std::to_string(dense_fill));
  std::cout << "floor covered: paper-fig4 " << normal_fill << ", dense " << dense_fill << "; objects per domain "
            << normal_objects << ", " << dense_objects << "\n";
  EXPECT_GT(normal_fill, 0.25);
  EXPECT_LT(normal_fill, 0.7);
  EXPECT_GT(dense_fill, 0.5);
  EXPECT_LT(dense_fill, 0.9);
  EXPECT_GT(dense_objects, 1.8 * normal_objects);
}

// Type frequencies pooled over containers.
std::map<std::string, double> Pooled(const std::vector<TypeCounts>& containers) {
  std::map<std::string, double> pooled;
  double total = 0;
  for (const TypeCounts& c : containers) {
    for (const auto& [type, n] : c) {
      pooled[type] += n;
      total += n;
    }
  }
  for (auto& [type, n] : pooled) n /= total;
  return pooled;
}

double L1(const std::map<std::string, double>& a, const std::map<std::string, double>& b) {
  double d = 0;
  std::map<std::string, double> all = a;
  for (const auto& [type, n] : b) all[type] += 0;
  for (const auto& [type, unused] : all) d += std::abs((a.count(type) ? a.at(type) : 0.0) - (b.count(type) ? b.at(type) : 0.0));
  return d;
}

TEST(KitchenTiersTest, TheTrainingShiftMovesTheTrainingThemesByTheStatedFractionAndOnlyThem) {
  const Catalog& catalog = testing::KitchenCatalog();
  KitchenDomainOptions shifted;
  shifted.training_shift = 0.6;
  const KitchenDomainGenerator same(catalog, KitchenDomainOptions{}, "test"), moved(catalog, shifted, "test");
  for (int t = 0; t < KitchenDomainGenerator::kThemes; ++t) {
    const std::vector<double>& own = same.ThemeMean(t, false);
    const std::vector<double>& next = same.ThemeMean((t + 1) % KitchenDomainGenerator::kThemes, false);
    double tv_next = 0, tv_moved = 0;
    for (size_t k = 0; k < own.size(); ++k) {
      EXPECT_NEAR(moved.ThemeMean(t, true)[k], 0.4 * own[k] + 0.6 * next[k], 1e-12);
      EXPECT_EQ(moved.ThemeMean(t, false)[k], own[k]);  // the test domains' model is untouched
      EXPECT_EQ(same.ThemeMean(t, true)[k], own[k]);
      tv_next += 0.5 * std::abs(own[k] - next[k]);
      tv_moved += 0.5 * std::abs(own[k] - moved.ThemeMean(t, true)[k]);
    }
    EXPECT_NEAR(tv_moved, 0.6 * tv_next, 1e-12);
  }
  // The test domains are the same domains; the training containers are not.
  for (uint64_t d = 0; d < 5; ++d) {
    EXPECT_EQ(same.Generate(9, d, Type("pot")).ToJson(catalog), moved.Generate(9, d, Type("pot")).ToJson(catalog));
  }
  const double shift = L1(Pooled(same.TrainingContainers(1, 3000)), Pooled(moved.TrainingContainers(1, 3000)));
  const double noise = L1(Pooled(same.TrainingContainers(1, 3000)), Pooled(same.TrainingContainers(2, 3000)));
  std::cout << "pooled type frequencies, L1: shift 0.6 " << shift << ", another seed " << noise << "\n";
  EXPECT_GT(shift, 5 * noise);
}

}  // namespace
}  // namespace rummage
