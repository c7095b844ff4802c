// The oracle is a lower bound in the rendered world: over the first 10 domains of mujoco-paper.json (10 cupboards,
// the PR2's head camera, the cup), no trial of any policy finds the target with fewer removals than the oracle on the
// same domain. The oracle of the front-layer model (the one it had before it planned with rendered views) fails
// this very check there: the head camera sees over shorter objects, and the objects that model would take out are
// not all in view when their turn comes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(RenderedOracleTest, NoPolicyFindsTheTargetWithFewerRemovalsThanTheOracle) {
  std::ifstream in(testing::SourcePath("benchmark/suites/mujoco-paper.json"));
  nlohmann::json suite = nlohmann::json::parse(in);
  suite["id"] = "test/mujoco-paper-oracle-v1";
  suite["name"] = "mujoco-paper-oracle";
  suite["catalog"] = testing::SourcePath("models/objects/catalog.json");
  suite["mujoco"]["robot_urdf"] = testing::SourcePath("models/robots/pr2/pr2.urdf");
  suite["mujoco"]["robot_extras"] = testing::SourcePath("models/robots/pr2/pr2_mjcf.json");
  suite["trials"] = 10;
  suite["targets"] = nlohmann::json::array({{{"type", "cup"}, {"label", "small"}}});
  suite["policies"].push_back({{"name", "oracle"}, {"label", "Oracle"}});
  suite["policies"].push_back({{"name", "oracle"}, {"label", "Front layer"}, {"params", {{"front_layer", true}}}});
  const std::string path = testing::WriteTempFile("mujoco-paper-oracle.json", suite.dump());
  const std::string out = std::filesystem::path(path).parent_path() / "mujoco-paper-oracle-results";
  std::filesystem::remove_all(out);
  const auto run = testing::RunRummage("bench run " + path + " -o " + out + " --no-progress");
  ASSERT_EQ(run.exit_code, 0) << run.err;

  std::map<int, std::map<std::string, nlohmann::json>> by_domain;  // domain -> label -> record
  std::ifstream records(out + "/trials.jsonl");
  for (std::string line; std::getline(records, line);) {
    const nlohmann::json r = nlohmann::json::parse(line);
    by_domain[r.at("domain").get<int>()][r.at("policy_label").get<std::string>()] = r;
  }
  ASSERT_EQ(by_domain.size(), 10u);
  int front_layer_beaten = 0, compared = 0;
  for (const auto& [domain, trials] : by_domain) {
    ASSERT_EQ(trials.size(), 5u) << "domain " << domain;
    const nlohmann::json& oracle = trials.at("Oracle");
    EXPECT_TRUE(oracle.at("found").get<bool>()) << "domain " << domain;
    const int bound = oracle.at("items_moved").get<int>();
    for (const auto& [label, r] : trials) {
      if (label == "Oracle" || !r.at("found").get<bool>()) continue;
      ++compared;
      EXPECT_GE(r.at("items_moved").get<int>(), bound) << label << " beat the oracle on domain " << domain;
    }
    const int front_layer = trials.at("Front layer").at("items_moved").get<int>();
    for (const auto& [label, r] : trials) {
      if (label != "Front layer" && r.at("found").get<bool>() && r.at("items_moved").get<int>() < front_layer) {
        ++front_layer_beaten;
        break;
      }
    }
  }
  EXPECT_EQ(compared, 40);
  EXPECT_GE(front_layer_beaten, 1) << "the front-layer oracle was a lower bound here too: the check proves less";
}

}  // namespace
}  // namespace rummage
