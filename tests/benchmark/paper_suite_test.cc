// The reduced paper suite (benchmark/suites/paper-fig4-ci.json) must show the paper's orderings (Sec. IV, Fig. 4).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

class PaperSuiteTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One run per test process: ctest runs these tests in parallel processes, which must not share a directory.
    dir_ = (std::filesystem::temp_directory_path() / "rummage_tests" / ("paper-fig4-ci-" + std::to_string(getpid())))
               .string();
    std::filesystem::remove_all(dir_);
    const auto run = testing::RunRummage("bench run " + testing::SourcePath("benchmark/suites/paper-fig4-ci.json") +
                                         " -o " + dir_ + " --no-progress");
    // No ASSERT here: a fatal failure in SetUpTestSuite makes googletest report the tests as skipped, which
    // ctest counts as passing. SetUp turns the error into a failure of every test instead.
    if (run.exit_code != 0) {
      setup_error_ = "the suite run failed: " + run.err;
      return;
    }
    std::ifstream in(dir_ + "/trials.jsonl");
    std::string line;
    while (std::getline(in, line)) {
      const auto r = nlohmann::json::parse(line);
      if (!r["found"].get<bool>()) setup_error_ += "not found: " + line + "\n";
      moved_[{r["target"], r["policy"]}].push_back(r["items_moved"].get<int>());
      by_domain_[{r["target"], r["domain"].get<int>()}][r["policy"]] = r["items_moved"].get<int>();
    }
  }
  void SetUp() override {
    ASSERT_TRUE(setup_error_.empty()) << setup_error_;
    ASSERT_FALSE(moved_.empty()) << "the suite wrote no trials";
  }
  static double Median(const std::string& target, const std::string& policy) {
    std::vector<int> v = moved_.at({target, policy});
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }
  // Fraction of trials that found the target within k moves.
  static double FoundWithin(const std::string& target, const std::string& policy, int k) {
    const auto& v = moved_.at({target, policy});
    return static_cast<double>(std::count_if(v.begin(), v.end(), [k](int m) { return m <= k; })) / v.size();
  }
  static std::string dir_, setup_error_;
  static std::map<std::pair<std::string, std::string>, std::vector<int>> moved_;
  static std::map<std::pair<std::string, int>, std::map<std::string, int>> by_domain_;
};

std::string PaperSuiteTest::dir_, PaperSuiteTest::setup_error_;
std::map<std::pair<std::string, std::string>, std::vector<int>> PaperSuiteTest::moved_;
std::map<std::pair<std::string, int>, std::map<std::string, int>> PaperSuiteTest::by_domain_;

TEST_F(PaperSuiteTest, SmallTargetCoOccurrenceBeatsSystematicAndSimIsCloseToSimGeom) {
  const double systematic = Median("cup", "systematic"), sim = Median("cup", "sim"), geom = Median("cup", "sim-geom");
  EXPECT_LE(sim, 0.5 * systematic);
  EXPECT_LE(geom, 0.5 * systematic);
  // "Sim ~ Sim+Geom": the gap between them is small next to their gap to Systematic.
  EXPECT_LT(std::abs(sim - geom), 0.5 * (systematic - std::max(sim, geom)));
}

TEST_F(PaperSuiteTest, LargeTargetSimGeomCurveDominates) {
  for (int k = 0; k <= 60; ++k) {
    EXPECT_GE(FoundWithin("pot", "sim-geom", k) + 0.02, FoundWithin("pot", "sim", k)) << "k = " << k;
    EXPECT_GE(FoundWithin("pot", "sim-geom", k) + 0.02, FoundWithin("pot", "systematic", k)) << "k = " << k;
  }
  EXPECT_LT(Median("pot", "sim-geom"), Median("pot", "sim"));
  EXPECT_LT(Median("pot", "sim"), Median("pot", "systematic"));
}

TEST_F(PaperSuiteTest, TheOracleIsNeverBeaten) {
  for (const auto& [key, policies] : by_domain_) {
    for (const auto& [policy, moved] : policies) {
      EXPECT_GE(moved, policies.at("oracle")) << policy << " on " << key.first << " domain " << key.second;
    }
  }
}

// The shipped paper suite is the paper's setting: its report quotes the paper's numbers.
TEST_F(PaperSuiteTest, TheReportQuotesThePaper) {
  const auto report = testing::RunRummage("bench report " + dir_ + " --no-plots");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = testing::ReadFile(dir_ + "/report.md");
  EXPECT_NE(md.find("Paper (Wong et al. 2013, Fig. 4a)"), std::string::npos) << md;
  EXPECT_NE(md.find("## How trials ended"), std::string::npos);
}

}  // namespace
}  // namespace rummage
