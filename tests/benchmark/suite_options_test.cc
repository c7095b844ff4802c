// Every option a suite can set is named once (core/options.h): set each field of each block out of bounds in a
// suite, and the error names that suite key; and docs/formats.md's tables are the lists' own.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "benchmark/runner/suite.h"
#include "core/error.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/shelf_sim/shelf_world.h"
#include "inference/prior_fit.h"
#include "planners/policy_registry.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

// A good suite of `world` with `block` set to `value` ("generator" keeps its name).
nlohmann::json SuiteWith(const std::string& world, const std::string& block, const nlohmann::json& value) {
  nlohmann::json suite = {{"name", "options"},
                          {"world", world},
                          {"catalog", testing::SourcePath("models/objects/catalog.json")},
                          {"generator", {{"name", "kitchen"}, {"containers", 2}}},
                          {"policies", {{{"name", "systematic"}}}},
                          {"targets", {{{"type", "cup"}}}},
                          {"trials", 1},
                          {"seed", 1}};
  for (const auto& [key, v] : value.items()) suite[block][key] = v;
  return suite;
}

// Loads the suite; the InputError's text, or "" when it loads.
std::string LoadError(const nlohmann::json& suite) {
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  WorldRegistry worlds;
  RegisterShelfWorld(worlds);
  RegisterMujocoWorld(worlds);
  const std::string path = testing::WriteTempFile("options_suite.json", suite.dump());
  try {
    LoadSuite(path, policies, worlds);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <typename Options>
void ExpectEveryFieldRefusedByItsKey(const OptionList<Options>& list, const std::string& world,
                                     const std::string& block) {
  ASSERT_EQ(LoadError(SuiteWith(world, block, nlohmann::json::object())), "") << "the good suite loads";
  for (const auto& field : list.fields()) {
    ASSERT_FALSE(field.outside.is_null()) << block << "." << field.key << " has no value outside its bounds";
    const std::string error = LoadError(SuiteWith(world, block, {{field.key, field.outside}}));
    EXPECT_NE(error.find("options_suite.json: " + block + "." + field.key + ": "), std::string::npos)
        << block << "." << field.key << " = " << field.outside.dump() << " gave: " << error;
  }
}

TEST(SuiteOptionsTest, EveryFieldOutOfBoundsIsRefusedByItsSuiteKey) {
  ExpectEveryFieldRefusedByItsKey(ShelfWorldOptions::Fields(), "shelf", "shelf");
  ExpectEveryFieldRefusedByItsKey(MujocoWorldOptions::Fields(), "mujoco", "mujoco");
  ExpectEveryFieldRefusedByItsKey(KitchenDomainOptions::Fields(), "shelf", "generator");
  ExpectEveryFieldRefusedByItsKey(PriorFitOptions::Fields(), "shelf", "prior_fit");
  ExpectEveryFieldRefusedByItsKey(Suite::GeneratorFields(), "shelf", "generator");
}

TEST(SuiteOptionsTest, EveryTopLevelNumberOutOfBoundsOrMissingIsRefusedByItsKey) {
  for (const auto& field : Suite::TopLevelFields().fields()) {
    nlohmann::json suite = SuiteWith("shelf", "generator", nlohmann::json::object());
    suite[field.key] = field.outside;
    EXPECT_NE(LoadError(suite).find("options_suite.json: " + field.key + ": "), std::string::npos)
        << field.key << " = " << field.outside.dump() << " gave: " << LoadError(suite);
    suite.erase(field.key);
    const std::string missing = LoadError(suite);
    EXPECT_EQ(missing.find("options_suite.json: " + field.key + ": missing field") != std::string::npos, field.required)
        << field.key << " left out gave: " << missing;
  }
}

TEST(SuiteOptionsTest, RulesAcrossFieldsNameTheirKey) {
  EXPECT_NE(LoadError(SuiteWith("shelf", "generator", {{"min_fill", 0.8}, {"max_fill", 0.5}}))
                .find("generator.min_fill: min_fill must not exceed max_fill"),
            std::string::npos);
  EXPECT_NE(LoadError(SuiteWith("mujoco", "mujoco", {{"layout", "ring"}, {"shelves_per_unit", 2}}))
                .find("mujoco.shelves_per_unit: a ring layout"),
            std::string::npos);
  EXPECT_NE(LoadError(SuiteWith("mujoco", "mujoco", {{"removal", "pr2-arm"}})).find("mujoco.removal: pr2-arm removals"),
            std::string::npos);
  EXPECT_NE(LoadError(SuiteWith("mujoco", "mujoco", {{"wdith", 320}})).find("mujoco: unknown field 'wdith'"),
            std::string::npos);
}

// docs/formats.md holds each list's table between <!-- options: NAME --> and <!-- /options -->.
TEST(SuiteOptionsTest, TheFormatsDocumentShowsEachListsOwnTable) {
  std::ifstream in(testing::SourcePath("docs/formats.md"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string docs = text.str();
  const auto expect_table = [&](const std::string& name, const std::string& table) {
    const std::string open = "<!-- options: " + name + " -->\n", close = "<!-- /options -->";
    const size_t start = docs.find(open);
    ASSERT_NE(start, std::string::npos) << "docs/formats.md has no " << open;
    const size_t end = docs.find(close, start);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(docs.substr(start + open.size(), end - start - open.size()), table)
        << "docs/formats.md's " << name << " table differs from the list; it should read:\n" << table;
  };
  expect_table("shelf", ShelfWorldOptions::Fields().MarkdownTable());
  expect_table("mujoco", MujocoWorldOptions::Fields().MarkdownTable());
  expect_table("generator", KitchenDomainOptions::Fields().MarkdownTable());
  expect_table("prior_fit", PriorFitOptions::Fields().MarkdownTable());
  expect_table("suite", Suite::TopLevelFields().MarkdownTable());
  expect_table("suite generator", Suite::GeneratorFields().MarkdownTable());
}

}  // namespace
}  // namespace rummage
