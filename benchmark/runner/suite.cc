#include "benchmark/runner/suite.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/data_paths.h"
#include "core/task_id.h"
#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

uint64_t Fnv1a(const std::string& text, uint64_t hash = 1469598103934665603ULL) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace

const OptionList<Suite>& Suite::TopLevelFields() {
  OptionList<Suite>::Field seed;
  seed.key = "seed";
  seed.type = "integer";
  seed.bounds = "[0, 2^64 - 1]";
  seed.meaning = "the suite's seed: every domain, trial and world stream is drawn from it";
  seed.read = [](const JsonField& value, Suite& s) { s.seed = value.AsUint64(); };
  seed.show = [](const Suite& s) { return std::to_string(s.seed); };
  seed.outside = -1;
  static const OptionList<Suite> list =
      OptionList<Suite>()
          .Int("trials", [](auto& s) -> auto& { return s.trials; }, Bounds::Closed(1, 10000000), "",
               "domains per target; every policy runs on the same domains")
          .Required()
          .Custom(std::move(seed))
          .Required()
          .Int("max_removals", [](auto& s) -> auto& { return s.max_removals; }, Bounds::Closed(1, 1000000), "",
               "a trial that has not found the target after this many removals ends with status `budget`")
          .Number("planning_budget_s", [](auto& s) -> auto& { return s.planning_budget_s; },
                  Bounds::OpenClosed(0, std::numeric_limits<double>::infinity()), "seconds",
                  "wall-clock seconds a decision should take at most (`inf`: unlimited), handed to policies as "
                  "`SearchContext::planning_budget_s`; the runner measures, it does not interrupt");
  return list;
}

const OptionList<Suite>& Suite::GeneratorFields() {
  static const OptionList<Suite> list = OptionList<Suite>().Int(
      "training_containers", [](auto& s) -> auto& { return s.training_containers; }, Bounds::Closed(2, 100000), "",
      "example containers generated from the same model, to which the prior is fitted once per suite");
  return list;
}

bool Suite::Learns() const {
  for (const SuitePolicy& p : policies) {
    if (p.learning == PriorLearning::kOnline) return true;
  }
  return false;
}

namespace {

int ReadCount(const JsonField& field, int low, int high) {
  const int value = field.AsNonNegativeInt32();
  if (value < low || value > high) field.Fail(fmt::format("expected an integer in [{}, {}], not {}", low, high, value));
  return value;
}

PriorLearning ReadLearningMode(const JsonField& field) {
  const std::string mode = field.AsString();
  if (mode == "fixed") return PriorLearning::kFixed;
  if (mode == "online") return PriorLearning::kOnline;
  field.Fail("unknown prior learning '" + mode + "' (known: fixed, online)");
}

}  // namespace

std::string Suite::Hash() const {
  return fmt::format("{:016x}", Fnv1a(world->DependencyText(), Fnv1a(catalog.ToJson().dump(), Fnv1a(json.dump()))));
}


std::string Suite::TrialsHash() const {
  nlohmann::json fixed = json;
  for (const char* key : {"policies", "id", "name", "version", "description", "tags"}) fixed.erase(key);
  return fmt::format("{:016x}", Fnv1a(catalog.ToJson().dump(), Fnv1a(fixed.dump())));
}

std::string Suite::WorldHash() const { return fmt::format("{:016x}", Fnv1a(world->DependencyText())); }

Suite LoadSuite(const std::string& name_or_path, const PolicyRegistry& registry, const WorldRegistry& worlds,
                const nlohmann::json* policies_override) {
  const std::string path = FindSuite(name_or_path, name_or_path);
  Suite suite;
  suite.path = path;
  suite.json = ReadJsonFile(path);
  if (policies_override != nullptr && suite.json.is_object()) suite.json["policies"] = *policies_override;
  const JsonField root(suite.json, path);
  // The keys read here; the suite's numbers come from TopLevelFields (read last, their keys known from the start).
  std::vector<std::string> known = {"id",        "name",      "version",    "description", "tags",    "world",  "catalog",
                                    "generator", "prior_fit",  "cost_model",  "policies", "targets", "prior_learning"};
  for (const WorldInfo& info : worlds.worlds()) known.push_back(info.name);  // each world's own options block
  std::vector<std::string> all = known;
  for (const std::string& key : Suite::TopLevelFields().Keys()) all.push_back(key);
  root.ExpectOnlyKeys(all);
  suite.name = root["name"].AsString();
  if (root.Has("id")) {
    suite.id = root["id"].AsString();
    if (!ParseTaskId(suite.id)) {
      root["id"].Fail("a task id is a namespace, '/', a name of a-z, 0-9 and '-', and '-v' with a version from 1 "
                      "(e.g. 'rummage/paper-fig4-v1'), not '" + suite.id.substr(0, 64) + "'");
    }
  }
  if (root.Has("tags")) {
    const JsonField tags = root["tags"];
    tags.ExpectArray();
    for (size_t i = 0; i < tags.Size(); ++i) suite.tags.push_back(tags[i].AsString());
  }
  const std::string world_name = root.Has("world") ? root["world"].AsString() : "shelf";
  const WorldInfo& world = worlds.Require(world_name, path, "world");
  for (const WorldInfo& other : worlds.worlds()) {
    if (other.name != world_name && root.Has(other.name)) {
      root[other.name].Fail("options for world '" + other.name + "', but the suite's world is '" + world_name +
                            "', which does not honour them");
    }
  }
  suite.catalog_path = ResolveBesideOrShipped(root["catalog"].AsString(), path);
  if (std::error_code error; !std::filesystem::is_regular_file(suite.catalog_path, error)) {
    root["catalog"].Fail("no such file " + suite.catalog_path + " (looked beside the suite and among the shipped suites)");
  }
  suite.catalog = Catalog::Load(suite.catalog_path);
  WorldConfig config;
  config.suite_path = path;
  config.options = root.Has(world_name) ? &suite.json.at(world_name) : nullptr;
  config.catalog = &suite.catalog;
  config.catalog_path = suite.catalog_path;
  if (root.Has("cost_model")) {
    const std::string model = root["cost_model"].AsString();
    if (!ParseCostModel(model, &config.cost_model)) {
      root["cost_model"].Fail("unknown cost model '" + model + "' (known: unit, volume)");
    }
  }
  suite.world = world.configure(config);

  const JsonField generator = root["generator"];
  const std::string generator_name = generator["name"].AsString();
  if (generator_name != "kitchen") generator["name"].Fail("unknown domain generator '" + generator_name + "' (known: kitchen)");
  // Two lists share the block: the generator's own keys and the suite's training_containers.
  std::vector<std::string> suite_keys = Suite::GeneratorFields().Keys(), generator_keys = KitchenDomainOptions::Fields().Keys();
  suite_keys.push_back("name");
  generator_keys.push_back("name");
  KitchenDomainOptions::Fields().Read(generator, &suite.generator, suite_keys);
  Suite::GeneratorFields().Read(generator, &suite, generator_keys);

  if (root.Has("prior_fit")) {
    PriorFitOptions::Fields().Read(root["prior_fit"], &suite.prior_fit);
  }
  PriorLearning default_learning = PriorLearning::kFixed;
  if (root.Has("prior_learning")) {
    const JsonField learning = root["prior_learning"];
    learning.ExpectOnlyKeys({"mode", "sequences"});
    default_learning = ReadLearningMode(learning["mode"]);
    if (learning.Has("sequences")) suite.learning_sequences = ReadCount(learning["sequences"], 1, 100000);
  }
  const JsonField policies = root["policies"];
  policies.ExpectArray();
  if (policies.Size() == 0) policies.Fail("expected at least one policy");
  for (size_t i = 0; i < policies.Size(); ++i) {
    const JsonField entry = policies[i];
    entry.ExpectOnlyKeys({"name", "label", "params", "prior"});
    SuitePolicy policy;
    policy.name = entry["name"].AsString();
    registry.Require(policy.name, path, entry["name"].path());
    policy.label = entry.Has("label") ? entry["label"].AsString() : policy.name;
    policy.params = entry.Has("params") ? entry["params"].value() : nlohmann::json();
    policy.values = registry.ValidateParams(policy.name, policy.params, path, entry.path() + ".params");
    registry.Create(policy.name, policy.values);  // a plugin whose factory fails is refused now, not in trial 1
    policy.learning = default_learning;
    policy.training_containers = suite.training_containers;
    if (entry.Has("prior")) {
      const JsonField prior = entry["prior"];
      prior.ExpectOnlyKeys({"learning", "training_containers"});
      if (prior.Has("learning")) policy.learning = ReadLearningMode(prior["learning"]);
      if (prior.Has("training_containers")) {
        policy.training_containers = ReadCount(prior["training_containers"], 2, 100000);
      }
    }
    for (const SuitePolicy& other : suite.policies) {
      if (other.label == policy.label) {
        entry.Fail("two policies share the label '" + policy.label + "'; give each entry its own \"label\"");
      }
    }
    suite.policies.push_back(policy);
  }

  const JsonField targets = root["targets"];
  targets.ExpectArray();
  if (targets.Size() == 0) targets.Fail("expected at least one target");
  for (size_t i = 0; i < targets.Size(); ++i) {
    const JsonField entry = targets[i];
    entry.ExpectOnlyKeys({"type", "label"});
    SuiteTarget target;
    target.name = entry["type"].AsString();
    target.type = static_cast<int>(suite.catalog.IndexOf(target.name, path, entry["type"].path()));
    target.label = entry.Has("label") ? entry["label"].AsString() : target.name;
    for (const SuiteTarget& other : suite.targets) {
      if (other.type == target.type) entry["type"].Fail("target '" + target.name + "' is listed twice");
      if (other.label == target.label) {
        entry.Fail("two targets share the label '" + target.label + "' (their figures would overwrite each other)");
      }
    }
    suite.targets.push_back(target);
  }
  Suite::TopLevelFields().Read(root, &suite, known);
  if (root.Has("prior_learning") && root["prior_learning"].Has("sequences")) {
    const JsonField sequences = root["prior_learning"]["sequences"];
    if (!suite.Learns()) sequences.Fail("learning sequences, but no policy's prior learns online");
    if (suite.trials % suite.learning_sequences != 0) {
      sequences.Fail(fmt::format("trials ({}) must be a multiple of the sequences ({}): every sequence has as many "
                                 "domains", suite.trials, suite.learning_sequences));
    }
  }
  // A target that fits in no container can never be found: refuse the suite now, not in trial 1.
  const KitchenDomainGenerator check(suite.catalog, suite.generator, path);
  for (size_t i = 0; i < suite.targets.size(); ++i) {
    bool fits = false;
    for (int c = 0; c < static_cast<int>(check.containers().size()); ++c) fits |= check.Fits(suite.targets[i].type, c);
    if (!fits) {
      throw InputError(path, "targets[" + std::to_string(i) + "].type",
                       "target '" + suite.targets[i].name + "' cannot fit in any container");
    }
    check.Generate(suite.seed, 0, suite.targets[i].type);  // throws if it cannot even be hidden
  }
  return suite;
}

}  // namespace rummage
