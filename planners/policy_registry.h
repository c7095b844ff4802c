// Name -> factory for search policies, with typed, documented parameters (so suites can set and sweep them).
// Built-ins are registered explicitly by RegisterBuiltinPolicies(); plugins add theirs through the plugin entry
// point (planners/plugin.h). No static-initialiser self-registration.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/registry.h"
#include "planners/policy.h"

namespace rummage {

struct ParamSpec {
  enum class Type { kInt, kDouble, kBool };
  std::string name;
  Type type = Type::kDouble;
  double default_value = 0.0;
  double min = 0.0, max = 0.0;  // inclusive range (ignored for kBool)
  std::string doc;
};

// Validated parameter values, defaults filled in.
class PolicyParams {
 public:
  double Double(const std::string& name) const { return values_.at(name); }
  int Int(const std::string& name) const { return static_cast<int>(values_.at(name)); }
  bool Bool(const std::string& name) const { return values_.at(name) != 0.0; }
  void Set(const std::string& name, double value) { values_[name] = value; }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
};

struct PolicyInfo {
  std::string name;
  std::string description;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Policy>(const PolicyParams&)> create;
};

class PolicyRegistry {
 public:
  // Throws InputError(origin, name, "duplicate policy name ...") if the name is taken, naming who took it; origin
  // names the plugin.
  void Register(PolicyInfo info, const std::string& origin = "built-in");
  const PolicyInfo* Find(const std::string& name) const { return policies_.Find(name); }
  // "built-in" or the plugin file that registered the policy.
  const std::string& OriginOf(const std::string& name) const { return policies_.OriginOf(name); }
  const std::vector<PolicyInfo>& policies() const { return policies_.entries(); }
  // Checks params (a JSON object, may be null) against the policy's specs: unknown names, wrong types, out of
  // range. Throws InputError(source, field + ".<param>", ...).
  PolicyParams ValidateParams(const std::string& name, const nlohmann::json& params, const std::string& source,
                              const std::string& field) const;
  // Throws InputError(origin, name, ...) if the factory throws or returns no policy.
  std::unique_ptr<Policy> Create(const std::string& name, const PolicyParams& params) const;
  // Throws InputError(source, field, "unknown policy ...") listing the known ones and saying how plugins add more.
  const PolicyInfo& Require(const std::string& name, const std::string& source, const std::string& field) const {
    return policies_.Require(name, source, field);
  }

 private:
  Registry<PolicyInfo> policies_{"policy", std::string("a policy from a plugin needs --plugin FILE.so")};
};

// Systematic, Sim, Sim+Geom, expected cost per item, information gain, oracle.
void RegisterBuiltinPolicies(PolicyRegistry& registry);

}  // namespace rummage
