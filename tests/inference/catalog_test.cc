#include "inference/catalog.h"

#include <gtest/gtest.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::ExpectInputError;
using testing::SourcePath;
using testing::WriteTempFile;

TEST(CatalogTest, LoadsTheShippedCatalog) {
  const Catalog catalog = Catalog::Load(SourcePath("models/objects/catalog.json"));
  ASSERT_EQ(catalog.size(), 9u);
  const auto pot = catalog.Find("pot");
  ASSERT_TRUE(pot.has_value());
  EXPECT_EQ(catalog.type(*pot).shape, Shape::kCylinder);
  EXPECT_GT(catalog.type(*pot).size[0], 0.2);
  EXPECT_FALSE(catalog.Find("unicorn").has_value());
}

TEST(CatalogTest, RoundTripsThroughJson) {
  const Catalog catalog = Catalog::Load(SourcePath("models/objects/catalog.json"));
  const Catalog again = Catalog::FromJson(catalog.ToJson(), "<again>");
  ASSERT_EQ(again.size(), catalog.size());
  for (size_t i = 0; i < catalog.size(); ++i) {
    EXPECT_EQ(again.type(i).name, catalog.type(i).name);
    EXPECT_EQ(again.type(i).size, catalog.type(i).size);
  }
}

struct BadCatalog {
  const char* name;
  const char* json;
  const char* field;
  const char* problem;
  friend void PrintTo(const BadCatalog& c, std::ostream* os) { *os << c.name; }
};

class BadCatalogTest : public ::testing::TestWithParam<BadCatalog> {};

TEST_P(BadCatalogTest, NamesFileAndField) {
  const std::string path = WriteTempFile("catalog.json", GetParam().json);
  ExpectInputError([&] { Catalog::Load(path); }, {path, GetParam().field, GetParam().problem});
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadCatalogTest,
    ::testing::Values(
        BadCatalog{"UnknownShape", R"({"types":[{"name":"a","shape":"cone","size":[1,1,1],"color":[0,0,0]}]})",
                   "types[0].shape", "unknown shape"},
        BadCatalog{"NegativeSize", R"({"types":[{"name":"a","shape":"box","size":[1,-1,1],"color":[0,0,0]}]})",
                   "types[0].size[1]", "expected a size in (0, 5] metres"},
        BadCatalog{"DuplicateName",
                   R"({"types":[{"name":"a","shape":"box","size":[1,1,1],"color":[0,0,0]},
                                {"name":"a","shape":"box","size":[1,1,1],"color":[0,0,0]}]})",
                   "types[1].name", "duplicate"},
        BadCatalog{"MissingSize", R"({"types":[{"name":"a","shape":"box","color":[0,0,0]}]})", "types[0].size",
                   "missing field"},
        BadCatalog{"WrongSizeLength", R"({"types":[{"name":"a","shape":"box","size":[1,1],"color":[0,0,0]}]})",
                   "types[0].size", "expected 3 numbers"},
        BadCatalog{"ColourOutOfRange", R"({"types":[{"name":"a","shape":"box","size":[1,1,1],"color":[0,2,0]}]})",
                   "types[0].color[1]", "[0, 1]"},
        BadCatalog{"OvalCylinder", R"({"types":[{"name":"a","shape":"cylinder","size":[1,2,1],"color":[0,0,0]}]})",
                   "types[0].size", "diameter"},
        BadCatalog{"EmptyList", R"({"types":[]})", "types", "at least one"},
        BadCatalog{"Malformed", R"({"types":[)", "", "malformed JSON"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(CatalogTest, MissingFileIsAnInputError) {
  ExpectInputError([] { Catalog::Load("/nonexistent/catalog.json"); }, {"/nonexistent/catalog.json", "cannot open"});
}

}  // namespace
}  // namespace rummage
