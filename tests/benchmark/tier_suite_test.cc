// The shipped tiers do what their descriptions say. paper-fig4-sparse: Systematic's numbers for the small target
// match the paper's Fig. 4a (median 12, 90 % of trials within 20) within the report's bootstrap intervals.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <unistd.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(TierSuiteTest, TheSparseTierMatchesThePapersSystematicNumbers) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "rummage_tests" / ("sparse-" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  const auto run = testing::RunRummage("bench run rummage/paper-fig4-sparse-v1 --policy systematic -o " + dir +
                                       " --no-progress --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = testing::RunRummage("bench report " + dir + " --no-plots --json");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const nlohmann::json summary = nlohmann::json::parse(report.out);
  bool checked = false;
  for (const auto& row : summary["rows"]) {
    if (row["target"] != "cup") continue;
    checked = true;
    EXPECT_EQ(row["trials"].get<int>(), 1000);
    EXPECT_LE(row["median_ci95"][0].get<double>(), 12.0) << row.dump();
    EXPECT_GE(row["median_ci95"][1].get<double>(), 12.0) << row.dump();
    EXPECT_LE(row["p90_ci95"][0].get<double>(), 20.0) << row.dump();
    EXPECT_GE(row["p90_ci95"][1].get<double>(), 20.0) << row.dump();
  }
  EXPECT_TRUE(checked) << summary.dump();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rummage
