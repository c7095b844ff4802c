// A benchmark suite file (docs/formats.md): which world and domain generator, which policies with which
// parameters, which targets, how many trials, and the seed. Parsed and fully validated before anything runs.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/kitchen_domains.h"
#include "env/world_registry.h"
#include "inference/catalog.h"
#include "inference/prior_fit.h"
#include "planners/policy_registry.h"

namespace rummage {

// How a policy's prior comes about: fitted once to the generated training containers (fixed), or refitted before
// every trial of a learning sequence to those and to every container that earlier trials of the sequence left fully
// known (online; benchmark/runner/prior_learning.h).
enum class PriorLearning { kFixed, kOnline };

struct SuitePolicy {
  std::string name;
  std::string label;
  nlohmann::json params;  // as written (null = defaults)
  PolicyParams values;    // validated, defaults filled in
  PriorLearning learning = PriorLearning::kFixed;  // "prior": {"learning"}, else the suite's prior_learning.mode
  int training_containers = 0;  // "prior": {"training_containers"}, else the generator block's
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
  // The task id with its version ("rummage/paper-fig4-v1", core/task_id.h); "" for a suite file that names none.
  std::string id;
  std::vector<std::string> tags;  // e.g. "paper-fig4": the report compares with the paper's numbers
  std::string catalog_path;  // resolved relative to the suite file
  Catalog catalog;
  KitchenDomainOptions generator;
  int training_containers = 9;
  PriorFitOptions prior_fit;
  std::shared_ptr<const WorldFactory> world;  // the configured world kind ("world", its block, "cost_model")
  std::vector<SuitePolicy> policies;
  std::vector<SuiteTarget> targets;
  int trials = 0;
  uint64_t seed = 0;
  int max_removals = 200;
  double planning_budget_s = std::numeric_limits<double>::infinity();
  // prior_learning.sequences: the domains split into this many learning sequences of trials / sequences domains
  // each, in order; each (sequence, policy) runs in order as one unit of work.
  int learning_sequences = 1;

  // The suite's own numbers, each named once: the top level's (trials, seed, max_removals, planning_budget_s) and
  // the generator block's training_containers (beside KitchenDomainOptions' keys).
  static const OptionList<Suite>& TopLevelFields();
  static const OptionList<Suite>& GeneratorFields();

  // Identifies what the results depend on: the suite text, the catalog contents and the world's further files
  // (object assets, robot) (FNV-1a, hex).
  std::string Hash() const;
  // What fixes the trials (their domains, targets, seeds, world options, budgets, cost model): the suite text less
  // its policies and descriptive fields (id, name, version, description, tags), and the catalog. Two results with
  // the same trials hash and world hash ran the same trials, whatever policies they compared.
  std::string TrialsHash() const;
  // The world's further files (object assets, robot).
  std::string WorldHash() const;
  size_t num_trials() const { return static_cast<size_t>(trials) * targets.size() * policies.size(); }
  // Whether some policy's prior learns online: then the suite runs (and shards) by learning sequence.
  bool Learns() const;
  int domains_per_sequence() const { return trials / learning_sequences; }
};

// Throws InputError(path, field, ...) on anything wrong: missing fields, unknown world, generator, policy,
// policy parameter or type, bad numbers, a field the chosen world does not honour (another world's block), a
// target that fits in no container.
// name_or_path: a suite file, or a shipped suite's name ("paper-fig4", core/data_paths.h). The suite's relative paths
// (catalog, robot) resolve beside it, then among the shipped suites, so a copied suite keeps working.
// policies (optional): a "policies" array that replaces the file's, validated as the file's would be (the suite's
// JSON, and so its hash, then holds it; its trials' domains, targets and seeds stay the suite's).
Suite LoadSuite(const std::string& name_or_path, const PolicyRegistry& policies, const WorldRegistry& worlds,
                const nlohmann::json* policies_override = nullptr);

}  // namespace rummage
