// Where the shipped data is found, and how a suite's relative paths find it (core/data_paths.h).
#include "core/data_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

namespace fs = std::filesystem;

// From the build tree, the data root is the source tree.
TEST(DataPathsTest, TheBuildTreeFindsTheSourceTreesData) {
  const std::optional<std::string> root = DataRoot();
  ASSERT_TRUE(root);
  EXPECT_TRUE(fs::exists(*root + "/benchmark/suites/paper-fig4.json"));
  const std::vector<std::string> names = ShippedSuiteNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "paper-fig4"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mujoco-pr2"), names.end());
}

TEST(DataPathsTest, SuitesAreFilesOrShippedNames) {
  const std::string file = testing::WriteTempFile("my-suite.json", "{}");
  EXPECT_EQ(FindSuite(file, "arg"), file);
  EXPECT_EQ(FindSuite("paper-fig4", "arg"), *DataRoot() + "/benchmark/suites/paper-fig4.json");
  EXPECT_EQ(FindSuite("paper-fig4.json", "arg"), *DataRoot() + "/benchmark/suites/paper-fig4.json");
  testing::ExpectInputError([] { FindSuite("paper-fig5", "arg"); },
                            {"arg", "no suite file 'paper-fig5' and no shipped suite of that name", "paper-fig4"});
  testing::ExpectInputError([] { FindSuite("some/dir/paper-fig4", "arg"); }, {"no suite file 'some/dir/paper-fig4'"});
  testing::ExpectInputError([] { FindSuite(std::string(100000, 'x'), "arg"); }, {"no suite file"});
}

// A path beside the suite wins; a copy elsewhere falls back on the shipped suites' folder; absolute paths stay.
TEST(DataPathsTest, RelativePathsResolveBesideTheFileThenAmongTheShippedSuites) {
  const std::string suite = testing::WriteTempFile("copies/suite.json", "{}");
  const std::string beside = testing::WriteTempFile("copies/catalog.json", "{}");
  EXPECT_EQ(ResolveBesideOrShipped("catalog.json", suite), fs::path(beside).lexically_normal().string());
  EXPECT_EQ(ResolveBesideOrShipped("../../models/objects/catalog.json", suite),
            *DataRoot() + "/models/objects/catalog.json");
  EXPECT_EQ(ResolveBesideOrShipped("/abs/catalog.json", suite), "/abs/catalog.json");
  EXPECT_EQ(ResolveBesideOrShipped("nowhere.json", suite),
            (fs::path(suite).parent_path() / "nowhere.json").lexically_normal().string());
}

TEST(DataPathsTest, TheEnvironmentOverridesTheRoot) {
  const std::string root = fs::path(testing::WriteTempFile("data-root/benchmark/suites/mine.json", "{}"))
                               .parent_path().parent_path().parent_path().string();
  fs::create_directories(root + "/models");
  setenv("RUMMAGE_DATA_DIR", root.c_str(), 1);
  EXPECT_EQ(DataRoot(), fs::path(root).lexically_normal().string());
  EXPECT_EQ(ShippedSuiteNames(), std::vector<std::string>{"mine"});
  unsetenv("RUMMAGE_DATA_DIR");
}

}  // namespace
}  // namespace rummage
