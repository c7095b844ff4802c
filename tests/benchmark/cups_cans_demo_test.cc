// The four properties the paper lists for its Fig. 2 demonstration (Sec. III-C).
#include "benchmark/demos/cups_cans.h"

#include <gtest/gtest.h>

#include <map>

namespace rummage {
namespace {

class CupsCansDemoTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    CupsCansOptions options;
    for (const CupsCansRow& row : RunCupsCansDemo(options)) by_prior_[row.prior].push_back(row);
  }
  static const std::vector<CupsCansRow>& Rows(const std::string& prior) { return by_prior_.at(prior); }
  static std::map<std::string, std::vector<CupsCansRow>> by_prior_;
};

std::map<std::string, std::vector<CupsCansRow>> CupsCansDemoTest::by_prior_;

TEST_F(CupsCansDemoTest, OneRowPerRevealForEachPrior) {
  for (const char* prior : {"weak", "moderate", "strong"}) {
    ASSERT_EQ(Rows(prior).size(), 16u);
    for (int k = 0; k <= 15; ++k) EXPECT_EQ(Rows(prior)[static_cast<size_t>(k)].revealed, k);
  }
}

TEST_F(CupsCansDemoTest, CanBecomesMoreLikelyAfterTheFirstCupWithModerateAndStrongPriors) {
  for (const char* prior : {"moderate", "strong"}) {
    EXPECT_GT(Rows(prior)[1].p_can, Rows(prior)[0].p_can + 0.05) << prior;
    EXPECT_GT(Rows(prior)[1].theta_can, Rows(prior)[0].theta_can) << prior;
  }
}

TEST_F(CupsCansDemoTest, FreeCapacityPutsPCanWellAboveThetaCan) {
  for (const char* prior : {"weak", "moderate", "strong"}) {
    for (int k = 0; k <= 8; ++k) {
      const CupsCansRow& r = Rows(prior)[static_cast<size_t>(k)];
      EXPECT_GT(r.p_can, r.theta_can + 0.2) << prior << " after " << k << " cups";
    }
  }
}

TEST_F(CupsCansDemoTest, CanProbabilityAndThetaFallFasterForWeakerPriors) {
  for (const char* prior : {"weak", "moderate", "strong"}) {
    const auto& rows = Rows(prior);
    EXPECT_LT(rows[14].p_can, rows[2].p_can) << prior;
    EXPECT_LT(rows[15].theta_can, rows[2].theta_can) << prior;
  }
  // Later in the sequence the weaker the prior, the lower P(can) and theta_can.
  for (int k : {8, 10, 12}) {
    const size_t i = static_cast<size_t>(k);
    EXPECT_LT(Rows("weak")[i].p_can, Rows("moderate")[i].p_can) << k;
    EXPECT_LT(Rows("moderate")[i].p_can, Rows("strong")[i].p_can) << k;
    EXPECT_LT(Rows("weak")[i].theta_can, Rows("moderate")[i].theta_can) << k;
    EXPECT_LT(Rows("moderate")[i].theta_can, Rows("strong")[i].theta_can) << k;
  }
}

TEST_F(CupsCansDemoTest, NothingFitsWhenNoCapacityIsLeft) {
  for (const char* prior : {"weak", "moderate", "strong"}) {
    const CupsCansRow& last = Rows(prior).back();
    EXPECT_EQ(last.p_can, 0.0) << prior;
    EXPECT_EQ(last.p_cup, 0.0) << prior;
    EXPECT_EQ(last.expected_hidden, 0.0) << prior;
    EXPECT_GT(Rows(prior)[14].p_can, 0.0) << prior;  // one slot left still allows a can
  }
}

TEST_F(CupsCansDemoTest, SameSeedSameCsv) {
  CupsCansOptions options;
  options.samples = 300;
  EXPECT_EQ(CupsCansCsv(RunCupsCansDemo(options)), CupsCansCsv(RunCupsCansDemo(options)));
}

}  // namespace
}  // namespace rummage
