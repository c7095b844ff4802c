// A benchmark suite file (docs/formats.md): which world and domain generator, which policies with which
// parameters, which targets, how many trials, and the seed. Parsed and fully validated before anything runs.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/kitchen_domains.h"
#include "env/mujoco/mujoco_world.h"
#include "env/shelf_sim/shelf_world.h"
#include "inference/catalog.h"
#include "inference/prior_fit.h"
#include "planners/policy_registry.h"

namespace rummage {

struct SuitePolicy {
  std::string name;
  std::string label;
  nlohmann::json params;  // as written (null = defaults)
  PolicyParams values;    // validated, defaults filled in
};

struct SuiteTarget {
  int type = -1;
  std::string name;
  std::string label;  // e.g. "small", "large"
};

struct Suite {
  std::string path;
  nlohmann::json json;  // the file as read
  std::string name;
  std::string world = "shelf";
  std::string catalog_path;  // resolved relative to the suite file
  Catalog catalog;
  KitchenDomainOptions generator;
  int training_containers = 9;
  PriorFitOptions prior_fit;
  ShelfWorldOptions world_options;
  MujocoWorldOptions mujoco;  // "world": "mujoco" only
  ObjectLibrary objects;      // "world": "mujoco" only: the catalog types' MJCF assets
  std::string asset_texts;    // their files' text and the robot's, which the results also depend on
  std::vector<SuitePolicy> policies;
  std::vector<SuiteTarget> targets;
  int trials = 0;
  uint64_t seed = 0;
  int max_removals = 200;

  // Identifies what the results depend on: the suite text, the catalog contents and, for MuJoCo suites, the object
  // assets' and the robot files' text (FNV-1a, hex).
  std::string Hash() const;
  size_t num_trials() const { return static_cast<size_t>(trials) * targets.size() * policies.size(); }
};

// Throws InputError(path, field, ...) on anything wrong: missing fields, unknown world, generator, policy,
// policy parameter or type, bad numbers, a target that fits in no container.
Suite LoadSuite(const std::string& path, const PolicyRegistry& registry);

}  // namespace rummage
