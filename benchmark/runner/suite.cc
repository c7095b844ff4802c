#include "benchmark/runner/suite.h"

#include <filesystem>

#include <fmt/format.h>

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

double OptionalNumber(const JsonField& parent, const char* key, double fallback) {
  return parent.Has(key) ? parent[key].AsFiniteDouble() : fallback;
}

// Refuses keys outside `known`, so a misspelt option is an error instead of a silent default.
void ExpectOnlyKeys(const JsonField& field, const std::vector<std::string>& known) {
  field.ExpectObject();
  for (const auto& [key, value] : field.value().items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) field.Fail("unknown field '" + key + "'");
  }
}

// A bounded integer field.
int BoundedInt(const JsonField& field, int64_t lo, int64_t hi) {
  const int64_t v = field.AsNonNegativeInt();
  if (v < lo || v > hi) field.Fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

}  // namespace

std::string Suite::Hash() const {
  return fmt::format("{:016x}", Fnv1a(asset_texts, Fnv1a(catalog.ToJson().dump(), Fnv1a(json.dump()))));
}

Suite LoadSuite(const std::string& path, const PolicyRegistry& registry) {
  Suite suite;
  suite.path = path;
  suite.json = ReadJsonFile(path);
  const JsonField root(suite.json, path);
  ExpectOnlyKeys(root, {"name", "version", "description", "world", "catalog", "generator", "prior_fit",
                        "cost_model", "policies", "targets", "trials", "seed", "max_removals", "mujoco"});
  suite.name = root["name"].AsString();
  if (root.Has("world")) suite.world = root["world"].AsString();
  if (suite.world != "shelf" && suite.world != "mujoco") {
    root["world"].Fail("unknown world '" + suite.world + "' (known: shelf, mujoco)");
  }
  if (root.Has("mujoco")) {
    const JsonField mujoco = root["mujoco"];
    ExpectOnlyKeys(mujoco, {"width", "height", "min_pixels", "cloud_stride", "settle_seconds", "robot_urdf",
                            "robot_extras", "miss_rate", "confusion_rate", "shelves_per_unit"});
    // The robot whose head camera looks (paths relative to the suite file); without one, fixed cameras.
    if (mujoco.Has("robot_urdf") != mujoco.Has("robot_extras")) {
      mujoco.Fail("robot_urdf and robot_extras go together");
    }
    if (mujoco.Has("robot_urdf")) {
      const std::filesystem::path dir = std::filesystem::path(path).parent_path();
      suite.mujoco.robot_urdf = (dir / mujoco["robot_urdf"].AsString()).lexically_normal().string();
      suite.mujoco.robot_extras = (dir / mujoco["robot_extras"].AsString()).lexically_normal().string();
      for (const auto& [field, file] : {std::pair{"robot_urdf", suite.mujoco.robot_urdf},
                                        std::pair{"robot_extras", suite.mujoco.robot_extras}}) {
        if (!std::filesystem::exists(file)) mujoco[field].Fail("no such file " + file);
      }
    }
    if (mujoco.Has("width")) suite.mujoco.width = BoundedInt(mujoco["width"], 16, 1920);
    if (mujoco.Has("height")) suite.mujoco.height = BoundedInt(mujoco["height"], 16, 1440);
    if (mujoco.Has("min_pixels")) suite.mujoco.min_pixels = BoundedInt(mujoco["min_pixels"], 1, 1000000);
    if (mujoco.Has("cloud_stride")) suite.mujoco.cloud_stride = BoundedInt(mujoco["cloud_stride"], 1, 64);
    if (mujoco.Has("shelves_per_unit")) suite.mujoco.shelves_per_unit = BoundedInt(mujoco["shelves_per_unit"], 1, 3);
    suite.mujoco.settle_seconds = OptionalNumber(mujoco, "settle_seconds", suite.mujoco.settle_seconds);
    suite.mujoco.miss_rate = OptionalNumber(mujoco, "miss_rate", suite.mujoco.miss_rate);
    suite.mujoco.confusion_rate = OptionalNumber(mujoco, "confusion_rate", suite.mujoco.confusion_rate);
    std::string mujoco_error;
    if (!suite.mujoco.IsValid(&mujoco_error)) mujoco.Fail(mujoco_error);
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  suite.catalog_path = (base / root["catalog"].AsString()).lexically_normal().string();
  suite.catalog = Catalog::Load(suite.catalog_path);
  if (suite.world == "mujoco") {
    suite.objects = ObjectLibrary::Load(suite.catalog, suite.catalog_path);
    // Length-prefixed, so moving text from one file to the next changes the hash.
    const auto add = [&](const std::string& text) { suite.asset_texts += std::to_string(text.size()) + ":" + text; };
    for (size_t i = 0; i < suite.catalog.size(); ++i) add(suite.objects.asset(static_cast<int>(i)).text);
    if (!suite.mujoco.robot_urdf.empty()) {
      add(ReadTextFile(suite.mujoco.robot_urdf));
      add(ReadTextFile(suite.mujoco.robot_extras));
    }
  }

  const JsonField generator = root["generator"];
  ExpectOnlyKeys(generator, {"name", "containers", "training_containers", "resolution", "min_fill", "max_fill",
                             "concentration"});
  const std::string generator_name = generator["name"].AsString();
  if (generator_name != "kitchen") generator["name"].Fail("unknown domain generator '" + generator_name + "' (known: kitchen)");
  if (generator.Has("containers")) suite.generator.containers = BoundedInt(generator["containers"], 1, 10);
  suite.generator.resolution = OptionalNumber(generator, "resolution", suite.generator.resolution);
  suite.generator.min_fill = OptionalNumber(generator, "min_fill", suite.generator.min_fill);
  suite.generator.max_fill = OptionalNumber(generator, "max_fill", suite.generator.max_fill);
  suite.generator.concentration = OptionalNumber(generator, "concentration", suite.generator.concentration);
  if (generator.Has("training_containers")) {
    suite.training_containers = BoundedInt(generator["training_containers"], 2, 100000);
  }
  std::string error;
  if (!suite.generator.IsValid(&error)) generator.Fail(error);

  if (root.Has("prior_fit")) {
    const JsonField fit = root["prior_fit"];
    ExpectOnlyKeys(fit, {"pseudo_count", "shrinkage_strength", "shrinkage_variance"});
    suite.prior_fit.pseudo_count = OptionalNumber(fit, "pseudo_count", suite.prior_fit.pseudo_count);
    suite.prior_fit.shrinkage_strength = OptionalNumber(fit, "shrinkage_strength", suite.prior_fit.shrinkage_strength);
    suite.prior_fit.shrinkage_variance = OptionalNumber(fit, "shrinkage_variance", suite.prior_fit.shrinkage_variance);
    if (!suite.prior_fit.IsValid(&error)) fit.Fail(error);
  }
  if (root.Has("cost_model")) {
    const std::string model = root["cost_model"].AsString();
    if (model == "unit") {
      suite.world_options.cost_model = ShelfWorldOptions::CostModel::kUnit;
    } else if (model == "volume") {
      suite.world_options.cost_model = ShelfWorldOptions::CostModel::kVolume;
    } else {
      root["cost_model"].Fail("unknown cost model '" + model + "' (known: unit, volume)");
    }
  }

  const JsonField policies = root["policies"];
  policies.ExpectArray();
  if (policies.Size() == 0) policies.Fail("expected at least one policy");
  for (size_t i = 0; i < policies.Size(); ++i) {
    const JsonField entry = policies[i];
    ExpectOnlyKeys(entry, {"name", "label", "params"});
    SuitePolicy policy;
    policy.name = entry["name"].AsString();
    registry.Require(policy.name, path, entry["name"].path());
    policy.label = entry.Has("label") ? entry["label"].AsString() : policy.name;
    policy.params = entry.Has("params") ? entry["params"].value() : nlohmann::json();
    policy.values = registry.ValidateParams(policy.name, policy.params, path, entry.path() + ".params");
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
    ExpectOnlyKeys(entry, {"type", "label"});
    SuiteTarget target;
    target.name = entry["type"].AsString();
    target.type = static_cast<int>(suite.catalog.IndexOf(target.name, path, entry["type"].path()));
    target.label = entry.Has("label") ? entry["label"].AsString() : target.name;
    for (const SuiteTarget& other : suite.targets) {
      if (other.type == target.type) entry["type"].Fail("target '" + target.name + "' is listed twice");
    }
    suite.targets.push_back(target);
  }
  suite.trials = BoundedInt(root["trials"], 1, 10000000);
  suite.seed = static_cast<uint64_t>(root["seed"].AsNonNegativeInt());
  if (root.Has("max_removals")) suite.max_removals = BoundedInt(root["max_removals"], 1, 1000000);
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
