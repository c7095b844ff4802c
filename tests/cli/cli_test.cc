// End-to-end tests of the rummage binary: outputs, determinism, and a one-line error with exit code 2 for every
// kind of bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <array>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::ExpectCleanError;
using testing::RunRummage;
using testing::SourcePath;
using testing::WriteTempFile;

const std::string kCatalog = SourcePath("models/objects/catalog.json");
const std::string kTraining = SourcePath("models/training/kitchen-example.json");
const std::string kContainer = SourcePath("models/containers/shelf-80x40x40.json");

std::string FitPrior() {
  const std::string prior = WriteTempFile("prior.json", "");
  const auto result = RunRummage("prior fit --catalog " + kCatalog + " --training " + kTraining + " -o " + prior);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return prior;
}

TEST(CliTest, EverySubcommandHasHelp) {
  for (const char* sub : {"", "prior", "prior fit", "posterior", "query", "demo", "demo cups-cans", "scene", "render",
                          "urdf2mjcf", "bench run", "bench report", "policies"}) {
    const auto result = RunRummage(std::string(sub) + " --help");
    EXPECT_EQ(result.exit_code, 0) << sub;
    EXPECT_NE(result.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(CliTest, PosteriorJsonHasTheDocumentedFieldsAndIsDeterministic) {
  const std::string prior = FitPrior();
  const std::string args = "posterior --prior " + prior + " --observed cup=3,glass=1 --samples 500 --seed 4 --json";
  const auto a = RunRummage(args);
  const auto b = RunRummage(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto json = nlohmann::json::parse(a.out);
  EXPECT_EQ(json["types"].size(), 9u);
  EXPECT_GT(json["theta_mean"]["cup"].get<double>(), json["theta_mean"]["pot"].get<double>());
  const auto& q = json["theta_quantiles"]["cup"];
  ASSERT_EQ(q.size(), 3u);
  EXPECT_LE(q[0].get<double>(), q[1].get<double>());
  EXPECT_LE(q[1].get<double>(), q[2].get<double>());
  EXPECT_GT(json["acceptance"].get<double>(), 0.5);
  EXPECT_GT(json["ess"].get<double>(), 100.0);
  const auto c = RunRummage("posterior --prior " + prior + " --observed cup=3,glass=1 --samples 500 --seed 5 --json");
  EXPECT_NE(a.out, c.out);
}

TEST(CliTest, QueryJsonHasProbabilitiesForEveryType) {
  const std::string prior = FitPrior();
  const auto result = RunRummage("query --catalog " + kCatalog + " --prior " + prior + " --container " + kContainer +
                                 " --observed cup=2 --samples 300 --seed 1 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["p_in"].size(), 9u);
  EXPECT_EQ(json["theta_mean"].size(), 9u);
  for (const auto& [type, p] : json["p_in"].items()) {
    EXPECT_GE(p.get<double>(), 0.0) << type;
    EXPECT_LE(p.get<double>(), 1.0) << type;
  }
  EXPECT_GT(json["expected_hidden"].get<double>(), 1.0);
}

TEST(CliTest, DemoWritesCsvAndPlots) {
  const std::string dir = std::filesystem::path(WriteTempFile("x", "")).parent_path().string() + "/demo";
  const auto result = RunRummage("demo cups-cans --samples 200 -o " + dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cups_cans.csv"));
  EXPECT_GT(std::filesystem::file_size(dir + "/cups_cans.png"), 10000u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/cups_cans.svg"));
}

// bench audit's summary is what its per-decision records say: recounted here from the JSON it writes, per target
// and policy (cases, P < 0.01, the map-clear share of those, the conditioned P, and trials with such a case).
TEST(CliTest, BeliefAuditSummaryRecountsFromItsDecisions) {
  const std::string out = WriteTempFile("audit.json", "");
  const auto result = RunRummage("bench audit " + SourcePath("benchmark/suites/paper-fig4-ci.json") +
                                 " --trials 0-47 -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("P|some<.01"), std::string::npos) << result.out;
  std::ifstream in(out);
  const nlohmann::json audit = nlohmann::json::parse(in);
  std::map<std::pair<std::string, std::string>, std::array<size_t, 6>> recount;
  bool some_estimate = false;
  for (const nlohmann::json& trial : audit["trials"]) {
    auto& r = recount[{trial["target"].get<std::string>(), trial["policy"].get<std::string>()}];
    size_t cases = 0, below = 0;
    for (const nlohmann::json& decision : trial["decisions"]) {
      for (const nlohmann::json& t : decision["hidden_targets"]) {
        ++cases;
        const bool low = t["p_target"].get<double>() < 0.01;
        below += low;
        const bool clear = t["short_by_free"].get<size_t>() + t["short_by_occupied"].get<size_t>() == 0;
        r[2] += low && clear && t["template_fits"].get<bool>();
        r[3] += t["p_given_some"].get<double>() < 0.01;
        EXPECT_LE(t["p_target"].get<double>(), t["p_given_some"].get<double>() + 1e-12);
        some_estimate |= !t["theta_target"].is_null();
        EXPECT_EQ(t["seen_counts"].size(), 9u);
        EXPECT_GE(t["true_counts"][0].get<int>() + t["true_counts"][8].get<int>(), 1);  // it holds a target
      }
    }
    r[0] += cases;
    r[1] += below;
    r[4] += cases > 0;
    r[5] += below > 0;
  }
  EXPECT_TRUE(some_estimate) << "no decision carried an estimate: the posterior fields went unchecked";
  ASSERT_FALSE(audit["summary"].empty());
  for (const nlohmann::json& row : audit["summary"]) {
    const auto& r = recount.at({row["target"].get<std::string>(), row["policy"].get<std::string>()});
    EXPECT_EQ(row["cases"].get<size_t>(), r[0]) << row;
    EXPECT_EQ(row["p_below_0_01"].get<size_t>(), r[1]) << row;
    EXPECT_EQ(row["p_below_0_01_map_clear"].get<size_t>(), r[2]) << row;
    EXPECT_EQ(row["p_given_some_below_0_01"].get<size_t>(), r[3]) << row;
    EXPECT_EQ(row["trials"].get<size_t>(), r[4]) << row;
    EXPECT_EQ(row["trials_p_below_0_01"].get<size_t>(), r[5]) << row;
  }
}

TEST(CliTest, BadInputsGiveOneLineErrorsAndExitTwo) {
  const std::string prior = FitPrior();
  const std::string bad_shape = WriteTempFile(
      "shape.json", R"({"types":[{"name":"a","shape":"cone","size":[1,1,1],"color":[0,0,0]}]})");
  ExpectCleanError(RunRummage("prior fit --catalog " + bad_shape + " --training " + kTraining + " -o -"),
                   {bad_shape, "types[0].shape", "unknown shape"});
  const std::string one = WriteTempFile("one.json", R"([{"cup": 2}])");
  ExpectCleanError(RunRummage("prior fit --catalog " + kCatalog + " --training " + one + " -o -"),
                   {one, "at least 2 training containers"});
  const std::string unknown = WriteTempFile("unknown.json", R"([{"cup": 2}, {"unicorn": 1}])");
  ExpectCleanError(RunRummage("prior fit --catalog " + kCatalog + " --training " + unknown + " -o -"),
                   {unknown, "[1].unicorn", "unknown object type"});
  const std::string singular =
      WriteTempFile("singular.json", R"({"types":["a","b","c"],"mu":[0,0],"sigma":[[1,1],[1,1]]})");
  ExpectCleanError(RunRummage("posterior --prior " + singular), {singular, "sigma", "positive definite"});
  ExpectCleanError(RunRummage("posterior --prior /no/such/prior.json"), {"/no/such/prior.json", "cannot open"});
  const std::string malformed = WriteTempFile("malformed.json", "{\"types\": [");
  ExpectCleanError(RunRummage("posterior --prior " + malformed), {malformed, "malformed JSON"});
  ExpectCleanError(RunRummage("posterior --prior " + prior + " --observed unicorn=2"),
                   {"--observed", "unicorn", "unknown object type"});
  ExpectCleanError(RunRummage("posterior --prior " + prior + " --observed cup=-1"), {"--observed", "cup", "count"});
  ExpectCleanError(RunRummage("posterior --prior " + prior + " --observed cup"), {"--observed", "type=count"});
  ExpectCleanError(RunRummage("posterior --prior " + prior + " --samples 0"), {"--samples", "at least 1"});
  const std::string flat = WriteTempFile("flat.json", R"({"name": "flat", "interior": [0.5, 0.3, 0]})");
  ExpectCleanError(RunRummage("query --catalog " + kCatalog + " --prior " + prior + " --container " + flat),
                   {flat, "interior[2]", "positive"});
  const std::string outside =
      WriteTempFile("outside.json", R"({"name": "c", "interior": [0.5, 0.3, 0.3], "known_free": [[1,1,1,2,2,2]]})");
  ExpectCleanError(RunRummage("query --catalog " + kCatalog + " --prior " + prior + " --container " + outside),
                   {outside, "known_free[0]", "outside"});
  const std::string other_types =
      WriteTempFile("other.json", R"({"types":["x","y"],"mu":[0],"sigma":[[1]]})");
  ExpectCleanError(RunRummage("query --catalog " + kCatalog + " --prior " + other_types + " --container " + kContainer),
                   {other_types, "types[0]", "not in the object catalog"});
  ExpectCleanError(RunRummage("posterior"), {"--prior"});
  ExpectCleanError(RunRummage("frobnicate"), {"frobnicate"});
}

// rummage scene writes the MJCF the MuJoCo world compiles, for a generated domain or a domain file.
TEST(CliTest, SceneWritesTheDomainsMjcf) {
  const std::string dir = std::filesystem::path(WriteTempFile("x", "")).parent_path().string();
  const auto generated = RunRummage("scene --catalog " + kCatalog + " --generate 4 -o " + dir + "/scene.xml --json");
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const auto summary = nlohmann::json::parse(generated.out);
  EXPECT_EQ(summary["containers"].get<int>(), 10);
  EXPECT_GT(summary["objects"].get<int>(), 20);
  // World, cupboards, side table, objects.
  EXPECT_EQ(summary["bodies"].get<int>(), 12 + summary["objects"].get<int>());
  std::ifstream in(dir + "/scene.xml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<body name=\"side_table\">"), std::string::npos);
  const std::string domain = WriteTempFile("domain.json", R"({"containers": [{"name": "c", "interior": [0.4, 0.3, 0.3],
      "resolution": 0.02}], "target": "cup",
      "objects": [{"type": "cup", "container": 0, "box": [0.0, 0.0, 0.0, 0.08, 0.08, 0.1]}]})");
  const auto from_file = RunRummage("scene --catalog " + kCatalog + " --domain " + domain + " --json");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(nlohmann::json::parse(from_file.out)["bodies"].get<int>(), 4);
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog), {"--domain", "--generate"});
  const std::string outside = WriteTempFile("outside-domain.json", R"({"containers": [{"name": "c",
      "interior": [0.4, 0.3, 0.3], "resolution": 0.02}], "target": "cup",
      "objects": [{"type": "cup", "container": 0, "box": [0.35, 0.0, 0.0, 0.43, 0.08, 0.1]}]})");
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog + " --domain " + outside + " -o " + dir + "/never.xml"),
                   {outside, "objects[0]"});
  const std::string unknown = WriteTempFile("unknown-domain.json", R"({"containers": [{"name": "c",
      "interior": [0.4, 0.3, 0.3], "resolution": 0.02}], "target": "cup",
      "objects": [{"type": "unicorn", "container": 0, "box": [0.0, 0.0, 0.0, 0.08, 0.08, 0.1]}]})");
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog + " --domain " + unknown), {unknown, "objects[0].type", "unicorn"});
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog + " --generate 1 --target unicorn"),
                   {"--target", "unknown object type"});
  const std::string no_assets = WriteTempFile(
      "no-assets.json", R"({"types":[{"name":"cup","shape":"cylinder","size":[0.08,0.08,0.1],"color":[0,1,0]}]})");
  ExpectCleanError(RunRummage("scene --catalog " + no_assets + " --domain " + domain),
                   {no_assets, "types[0].mjcf", "no MJCF asset"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/never.xml"));
}

TEST(CliTest, FailedFitLeavesNoOutputFile) {
  const std::string one = WriteTempFile("one.json", R"([{"cup": 2}])");
  const std::string out = std::filesystem::path(one).parent_path().string() + "/never.json";
  std::filesystem::remove(out);
  ExpectCleanError(RunRummage("prior fit --catalog " + kCatalog + " --training " + one + " -o " + out), {one});
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rummage
