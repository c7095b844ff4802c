// rummage demo pr2 (benchmark/demos/pr2_search.h): the paper's PR2 demonstration, its narrative asserted on the
// numbers the model gives, not eyeballed; repeatable by seed; bad demo files refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "benchmark/demos/pr2_search.h"
#include "core/json_io.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using Pr2DemoTest = testing::EglTest;

const std::string kDemo = testing::SourcePath("models/demos/pr2-search/demo.json");

// The shipped demo file with every path made absolute (so the copy may live anywhere) and `edit` applied.
std::string EditedDemo(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json demo = ReadJsonFile(kDemo);
  const std::string dir = testing::SourcePath("models/demos/pr2-search/");
  for (const char* key : {"catalog", "training", "domain"}) demo[key] = dir + demo[key].get<std::string>();
  for (const char* key : {"robot_urdf", "robot_extras"}) demo["mujoco"][key] = dir + demo["mujoco"][key].get<std::string>();
  edit(demo);
  return testing::WriteTempFile(name, demo.dump(2));
}

int Argmax(const std::vector<double>& p) { return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin()); }

// Fig. 6, a to d, on the numbers: N = 0, S = 1, E = 2, W = 3 in the shipped domain.
void ExpectThePapersNarrative(const Pr2SearchResult& r) {
  ASSERT_EQ(r.cupboards, (std::vector<std::string>{"N", "S", "E", "W"}));
  ASSERT_EQ(r.steps.size(), 4u) << "the first looks and three removals";
  const auto& a = r.steps[0].p_target;
  // (a) N and S are the likely ones, N more so.
  EXPECT_EQ(Argmax(a), 0);
  EXPECT_GT(a[1], a[2]);
  EXPECT_GT(a[1], a[3]);
  // (b) exploring N reveals a red object: N falls, S becomes the likeliest and the one-cup reading of S rises.
  const Pr2SearchStep& b = r.steps[1];
  EXPECT_EQ(b.container, 0);
  EXPECT_NE(std::find(b.seen.begin(), b.seen.end(), "red_box"), b.seen.end());
  EXPECT_LT(b.p_target[0], a[0]);
  EXPECT_EQ(Argmax(b.p_target), 1);
  EXPECT_GT(b.p_the_one[1], r.steps[0].p_the_one[1]);
  // (c) a removal from S shows there is no room left for a cup there.
  const Pr2SearchStep& c = r.steps[2];
  EXPECT_EQ(c.container, 1);
  EXPECT_EQ(c.p_target[1], 0.0);
  EXPECT_EQ(Argmax(c.p_target), 0);
  // (d) back to N: taking the red box out reveals the cup.
  const Pr2SearchStep& d = r.steps[3];
  EXPECT_EQ(d.container, 0);
  EXPECT_EQ(d.what, "remove red_box from N");
  EXPECT_TRUE(d.target_seen);
  EXPECT_EQ(d.p_target[0], 1.0);
  EXPECT_EQ(r.episode.status, EpisodeStatus::kFound);
  EXPECT_EQ(r.episode.refusals, 0);
  EXPECT_TRUE(NarrativeDepartures(r).empty());
  // The arm did it, in seconds of motion, without knocking the rest about.
  EXPECT_GT(r.episode.motion_s, 30.0);
  EXPECT_LT(r.episode.max_disturbance_m, 0.02);
}

TEST_F(Pr2DemoTest, TheShippedDemoFollowsThePapersNarrative) { ExpectThePapersNarrative(RunPr2Search(kDemo)); }

// Not one lucky seed: the world's and the sampler's randomness differ, the story does not.
TEST_F(Pr2DemoTest, TheNarrativeHoldsForOtherSeeds) {
  for (const int seed : {1, 2}) {
    SCOPED_TRACE(seed);
    ExpectThePapersNarrative(RunPr2Search(EditedDemo("seed.json", [&](nlohmann::json& d) { d["seed"] = seed; })));
  }
}

TEST_F(Pr2DemoTest, TheSameSeedGivesTheSameRun) {
  const Pr2SearchResult a = RunPr2Search(kDemo), b = RunPr2Search(kDemo);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(a.steps[k].what, b.steps[k].what);
    EXPECT_EQ(a.steps[k].p_target, b.steps[k].p_target);
    EXPECT_EQ(a.steps[k].motion_s, b.steps[k].motion_s);
  }
  EXPECT_EQ(Pr2SearchCsv(a), Pr2SearchCsv(b));
}

// Sim reads P(target) off the type posterior alone, so it cannot see that S has no room left for a cup (the
// paper's point in (c)): the narrative check says where the run departs.
TEST_F(Pr2DemoTest, SimWithoutSpatialReasoningDepartsAndIsToldWhere) {
  const Pr2SearchResult r =
      RunPr2Search(EditedDemo("sim.json", [](nlohmann::json& d) { d["policy"] = {{"name", "sim"}, {"params", {{"samples", 300}}}}; }));
  const std::vector<std::string> departures = NarrativeDepartures(r);
  ASSERT_FALSE(departures.empty());
  bool c_named = false;
  for (const std::string& line : departures) c_named |= line.rfind("(c)", 0) == 0 || line.rfind("(d)", 0) == 0;
  EXPECT_TRUE(c_named) << departures.front();
}

// The command prints a row per step, writes the CSV (a row per step and cupboard) and the JSON, and fails with one
// line when the run departs from the narrative.
TEST_F(Pr2DemoTest, TheCommandWritesItsTableAndFailsLoudlyOffTheNarrative) {
  const std::string out = std::filesystem::path(testing::WriteTempFile("marker", "")).parent_path() / "pr2-out";
  const testing::CommandResult ok = testing::RunRummage("demo pr2 --no-video --demo " + kDemo + " -o " + out);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("remove red_box from N"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("narrative (Fig. 6 a-d) holds"), std::string::npos);
  std::ifstream csv(out + "/pr2_search.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 4 * 4);
  const nlohmann::json json = ReadJsonFile(out + "/pr2_search.json");
  EXPECT_EQ(json["status"], "found");
  EXPECT_EQ(json["narrative_holds"], true);
  EXPECT_EQ(json["steps"].size(), 4u);
  const std::string sim = EditedDemo("sim-cli.json", [](nlohmann::json& d) { d["policy"] = {{"name", "sim"}}; });
  testing::ExpectCleanError(testing::RunRummage("demo pr2 --no-video --demo " + sim + " -o " + out + "-sim"),
                            {sim, "departs from the paper's narrative", "(c)"});
}

// A run that goes another way is described step by step.
TEST(Pr2DemoRules, DeparturesNameTheStepsThatWentOtherwise) {
  Pr2SearchResult r;
  r.cupboards = {"N", "S", "E", "W"};
  r.episode.status = EpisodeStatus::kFound;
  r.steps.push_back({"first looks", -1, {}, false, {0.2, 0.5, 0.1, 0.1}, ProbabilityOfTheOneTarget({0.2, 0.5, 0.1, 0.1}), 0});
  r.steps.push_back({"remove x from S", 1, {"brown_box"}, false, {0.2, 0.0, 0.1, 0.1}, ProbabilityOfTheOneTarget({0.2, 0.0, 0.1, 0.1}), 0});
  const std::vector<std::string> d = NarrativeDepartures(r);
  const auto has = [&](const std::string& prefix) {
    return std::any_of(d.begin(), d.end(), [&](const std::string& line) { return line.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(has("(a) after the first looks the likeliest is S"));
  EXPECT_TRUE(has("(b) the first removal is from S"));
  EXPECT_TRUE(has("(b) the first removal revealed no red object"));
  EXPECT_TRUE(has("1 removals, not 3"));
}

TEST_F(Pr2DemoTest, BadDemoFilesAreRefusedByName) {
  testing::ExpectInputError([] { RunPr2Search("/nonexistent/demo.json"); }, {"/nonexistent/demo.json"});
  const auto refused = [](const char* name, const std::function<void(nlohmann::json&)>& edit,
                          const std::vector<std::string>& fragments) {
    const std::string file = EditedDemo(name, edit);
    std::vector<std::string> all = fragments;
    all.push_back(file);
    testing::ExpectInputError([&] { RunPr2Search(file); }, all);
  };
  refused("key.json", [](nlohmann::json& d) { d["colour"] = 1; }, {"colour"});
  refused("policy.json", [](nlohmann::json& d) { d["policy"]["name"] = "psychic"; }, {"policy.name", "psychic"});
  refused("params.json", [](nlohmann::json& d) { d["policy"]["params"]["samples"] = -3; }, {"policy.params.samples"});
  refused("layout.json", [](nlohmann::json& d) { d["mujoco"]["layout"] = "hexagon"; }, {"mujoco.layout", "hexagon"});
  refused("domain.json", [](nlohmann::json& d) { d["domain"] = "/nonexistent/domain.json"; }, {"domain", "no such file"});
  refused("seed.json", [](nlohmann::json& d) { d["seed"] = "soon"; }, {"seed"});
}

}  // namespace
}  // namespace rummage
