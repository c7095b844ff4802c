// The prior that learns while it searches (benchmark/runner/prior_learning.h): each trial's refit is a batch fit on
// the containers its sequence had learnt, a resumed or sharded run equals an uninterrupted one, the merge refuses a
// broken sequence, what is learnt is what the searcher really knows, and learning suites are validated.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "benchmark/runner/prior_learning.h"
#include "benchmark/runner/results_store.h"
#include "benchmark/runner/suite.h"
#include "benchmark/runner/suite_runner.h"
#include "benchmark/runner/trial.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "planners/policies/builtin_policies.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::RunRummage;
using testing::WriteTempFile;

// 6 domains in 2 sequences of 3; an online learner beside the same policy with a fixed prior.
std::string LearningSuite(const std::string& extra = R"("sequences": 2)", int trials = 6,
                          const std::string& online = R"({"learning": "online"})") {
  return R"({"name": "learning-test", "world": "shelf", "catalog": ")" +
         testing::SourcePath("models/objects/catalog.json") +
         R"(", "generator": {"name": "kitchen", "containers": 10, "training_containers": 3},
         "prior_learning": {"mode": "fixed", )" + extra + R"(},
         "policies": [{"name": "expected-cost", "label": "online", "params": {"samples": 40}, "prior": )" + online +
         R"(}, {"name": "expected-cost", "label": "fixed", "params": {"samples": 40}}],
         "targets": [{"type": "cup"}, {"type": "pot"}], "trials": )" + std::to_string(trials) + R"(, "seed": 11})";
}

std::string Dir(const std::string& name) {
  const std::string dir = std::filesystem::path(WriteTempFile("anchor", "")).parent_path().string() + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::map<size_t, nlohmann::json> Records(const std::string& dir) {
  std::map<size_t, nlohmann::json> records;
  std::ifstream in(dir + "/trials.jsonl");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line);
    record.erase("timing");
    records[record.at("trial").get<size_t>()] = record;
  }
  return records;
}

struct Registries {
  PolicyRegistry policies;
  WorldRegistry worlds;
  Registries() {
    RegisterBuiltinPolicies(policies);
    RegisterShelfWorld(worlds);
  }
};

TEST(PriorLearningTest, EachRefitIsABatchFitOnWhatTheSequenceHadLearnt) {
  Registries registries;
  const Suite suite = LoadSuite(WriteTempFile("learning.json", LearningSuite()), registries.policies, registries.worlds);
  ASSERT_TRUE(suite.Learns());
  RunOptions options;
  options.output_dir = Dir("learning-batch");
  options.progress = false;
  options.threads = 2;
  ASSERT_EQ(RunSuite(suite, registries.policies, options).ran, suite.num_trials());
  const std::map<size_t, nlohmann::json> records = Records(options.output_dir);

  const SuiteSetup setup(suite, registries.policies);
  for (int sequence = 0; sequence < 2; ++sequence) {
    // The batch: the policy's 3 generated containers, then what every earlier trial of the sequence learnt.
    std::vector<TypeCounts> batch = setup.TrainingContainers(3);
    size_t learnt = 0;
    for (size_t trial : SequenceTrials(suite, sequence, /*policy=*/0)) {
      const nlohmann::json& stored = records.at(trial);
      EXPECT_EQ(stored["learning"]["prior_containers"], batch.size()) << "trial " << trial;
      const CompositionPrior prior = setup.Fit(batch, "batch");
      const TrialPrior given{&prior, static_cast<int>(batch.size()), true};
      nlohmann::json again = RunTrial(setup, TrialKey::FromIndex(suite, trial), {}, nullptr, &given).ToJson();
      again.erase("timing");
      EXPECT_EQ(again, stored) << "trial " << trial;
      for (const nlohmann::json& c : stored["learning"]["learnt_containers"]) {
        TypeCounts counts;
        for (const auto& [type, n] : c.items()) counts[type] = n.get<double>();
        batch.push_back(counts);
        ++learnt;
      }
    }
    EXPECT_GT(learnt, 0u) << "sequence " << sequence << " learnt nothing: the check above would be vacuous";
  }
  // The fixed policy's prior stays its 3 containers and it learns nothing.
  for (size_t trial : SequenceTrials(suite, 1, /*policy=*/1)) {
    EXPECT_EQ(records.at(trial)["learning"]["prior_containers"], 3);
    EXPECT_TRUE(records.at(trial)["learning"]["learnt_containers"].empty());
  }
}

TEST(PriorLearningTest, ResumedAndShardedSequencesEqualAnUninterruptedRun) {
  const std::string suite = WriteTempFile("learning.json", LearningSuite());
  const std::string whole = Dir("learning-whole"), resumed = Dir("learning-resumed"), sharded = Dir("learning-sharded");
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + whole + " --no-progress --threads 1").exit_code, 0);
  for (int stop : {5, 4, 100}) {  // cut inside a sequence twice, then finish
    const auto run = RunRummage("bench run " + suite + " -o " + resumed + " --no-progress --threads 2 --stop-after " +
                                std::to_string(stop));
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  EXPECT_EQ(Records(resumed), Records(whole));
  for (int k = 0; k < 2; ++k) {
    const auto run = RunRummage("bench run " + suite + " -o " + sharded + " --shard " + std::to_string(k) +
                                "/2 --no-progress --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(nlohmann::json::parse(run.out).at("total"), 12);  // one whole sequence: 3 domains x 2 targets x 2
  }
  const auto merged = RunRummage("bench merge " + sharded);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(Records(sharded), Records(whole));
  const auto report = RunRummage("bench report " + whole + " --json --no-plots");
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const nlohmann::json learning = nlohmann::json::parse(report.out).at("learning");
  EXPECT_EQ(learning.at("sequences"), 2);
  EXPECT_EQ(learning.at("policies").size(), 2u);
}

TEST(PriorLearningTest, TheMergeAndResumeRefuseABrokenSequence) {
  const std::string suite = WriteTempFile("learning.json", LearningSuite());
  const std::string sharded = Dir("learning-broken");
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(RunRummage("bench run " + suite + " -o " + sharded + " --shard " + std::to_string(k) + "/2 --no-progress")
                  .exit_code,
              0);
  }
  // A record of the online learner whose prior was fitted to other containers than its predecessors taught.
  const std::string path = ResultsStore::TrialsPath(sharded + "/shard-1-of-2");
  std::ifstream in(path);
  std::string text, line;
  bool edited = false;
  while (std::getline(in, line)) {
    nlohmann::json r = nlohmann::json::parse(line);
    if (!edited && r["policy_label"] == "online" && r["learning"]["prior_containers"].get<int>() > 3) {
      r["learning"]["prior_containers"] = r["learning"]["prior_containers"].get<int>() + 1;
      edited = true;
    }
    text += r.dump() + "\n";
  }
  in.close();
  ASSERT_TRUE(edited);
  std::ofstream(path) << text;
  const auto merged = RunRummage("bench merge " + sharded);
  EXPECT_EQ(merged.exit_code, 2);
  EXPECT_NE(merged.err.find("learning sequence 1 of policy 0 is not whole"), std::string::npos) << merged.err;
  EXPECT_FALSE(std::filesystem::exists(sharded + "/trials.jsonl"));

  // A results file with a gap in a sequence (its first trial missing) is not resumed.
  const std::string gap = Dir("learning-gap");
  ASSERT_EQ(RunRummage("bench run " + suite + " -o " + gap + " --no-progress --stop-after 4 --threads 1").exit_code, 0);
  std::ifstream gin(ResultsStore::TrialsPath(gap));
  std::string kept;
  bool dropped = false;
  while (std::getline(gin, line)) {
    if (!dropped && nlohmann::json::parse(line)["trial"] == 0) {
      dropped = true;
      continue;
    }
    kept += line + "\n";
  }
  gin.close();
  ASSERT_TRUE(dropped);
  std::ofstream(ResultsStore::TrialsPath(gap)) << kept;
  const auto resume = RunRummage("bench run " + suite + " -o " + gap + " --no-progress");
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_NE(resume.err.find("runs in order"), std::string::npos) << resume.err;
}

// Over random domains and an exhaustive policy: every container the searcher counts as fully known holds exactly
// what it saw there, and those known from the first looks are left out of what a trial teaches.
TEST(PriorLearningTest, FullyKnownContainersHoldExactlyWhatWasSeen) {
  Registries registries;
  const Suite suite = LoadSuite(WriteTempFile("learning.json", LearningSuite(R"("sequences": 1)", 12)),
                                registries.policies, registries.worlds);
  const SuiteSetup setup(suite, registries.policies);
  int known = 0;
  for (int domain = 0; domain < 12; ++domain) {
    TrialWorld world = BuildTrialWorld(setup, TrialKey{domain, 0, 0});
    const std::unique_ptr<Policy> policy = registries.policies.Create("systematic", PolicyParams{});
    SearchBelief belief(setup.prior, suite.catalog, world.domain->containers, policy->posterior_options());
    Rng rng(static_cast<uint64_t>(domain));
    EpisodeOptions options;
    options.max_removals = 200;
    RunEpisode(*world.world, *policy, belief, SearchTask(suite.targets[0].type, world.domain.get()), rng, options);
    for (int c : FullyKnownContainers(belief)) {
      TypeCounts truth;
      for (int id : world.domain->ObjectsIn(c)) {
        truth[suite.catalog.type(static_cast<size_t>(world.domain->objects[static_cast<size_t>(id)].type)).name] += 1;
      }
      EXPECT_EQ(SeenCounts(belief, c, suite.catalog), truth) << "domain " << domain << " container " << c;
      ++known;
    }
  }
  EXPECT_GT(known, 12);
}

TEST(PriorLearningTest, BadLearningSuitesAreRefusedNamingTheField) {
  Registries registries;
  const auto load = [&](const std::string& text) {
    LoadSuite(WriteTempFile("bad-learning.json", text), registries.policies, registries.worlds);
  };
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 4)")); },
                            {"prior_learning.sequences", "multiple of the sequences"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 0)")); }, {"prior_learning.sequences", "[1, 100000]"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 2)", 6, R"({"learning": "fixed"})")); },
                            {"prior_learning.sequences", "no policy's prior learns online"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 2)", 6, R"({"learning": "sometimes"})")); },
                            {"policies[0].prior.learning", "unknown prior learning 'sometimes'"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 2)", 6, R"({"training_containers": 1})")); },
                            {"policies[0].prior.training_containers", "[2, 100000]"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 2)", 6, R"({"learns": "online"})")); },
                            {"policies[0].prior", "learns"});
  testing::ExpectInputError([&] { load(LearningSuite(R"("sequences": 2, "rate": 1)")); }, {"prior_learning", "rate"});
}

}  // namespace
}  // namespace rummage
