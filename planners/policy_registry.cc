#include "planners/policy_registry.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"

namespace rummage {

void PolicyRegistry::Register(PolicyInfo info, const std::string& origin) {
  if (info.name.empty() || !info.create) throw InputError(origin, "policy", "a policy needs a name and a factory");
  policies_.Add(std::move(info), origin);
}

PolicyParams PolicyRegistry::ValidateParams(const std::string& name, const nlohmann::json& params,
                                            const std::string& source, const std::string& field) const {
  const PolicyInfo& info = Require(name, source, field);
  PolicyParams values;
  for (const ParamSpec& spec : info.params) values.Set(spec.name, spec.default_value);
  if (params.is_null()) return values;
  if (!params.is_object()) throw InputError(source, field, "expected an object of parameters");
  for (const auto& [key, value] : params.items()) {
    const std::string where = field + "." + key;
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& s : info.params) {
      if (s.name == key) spec = &s;
    }
    if (spec == nullptr) {
      std::string names;
      for (const ParamSpec& s : info.params) names += (names.empty() ? "" : ", ") + s.name;
      throw InputError(source, where, "policy '" + name + "' has no parameter '" + key + "' (" +
                                          (names.empty() ? std::string("it takes none") : "it has: " + names) + ")");
    }
    double v = 0.0;
    switch (spec->type) {
      case ParamSpec::Type::kBool:
        if (!value.is_boolean()) throw InputError(source, where, "expected true or false");
        v = value.get<bool>() ? 1.0 : 0.0;
        break;
      case ParamSpec::Type::kInt:
        // 300.0 is the integer 300 (JSON writers and Python's json print whole floats so); 300.5 is not.
        if (value.is_number_integer()) {
          v = static_cast<double>(value.get<int64_t>());
        } else if (value.is_number_float() && std::isfinite(value.get<double>()) &&
                   value.get<double>() == std::floor(value.get<double>()) && std::fabs(value.get<double>()) < 1e15) {
          v = value.get<double>();
        } else {
          throw InputError(source, where, "expected an integer, not " + value.dump());
        }
        break;
      case ParamSpec::Type::kDouble:
        if (!value.is_number() || !std::isfinite(value.get<double>())) {
          throw InputError(source, where, "expected a finite number");
        }
        v = value.get<double>();
        break;
    }
    if (spec->type != ParamSpec::Type::kBool && (v < spec->min || v > spec->max)) {
      throw InputError(source, where, fmt::format("{:g} is out of range [{:g}, {:g}]", v, spec->min, spec->max));
    }
    values.Set(key, v);
  }
  return values;
}

std::unique_ptr<Policy> PolicyRegistry::Create(const std::string& name, const PolicyParams& params) const {
  const PolicyInfo* info = Find(name);
  if (info == nullptr) throw InputError("policy", name, "unknown policy");
  std::unique_ptr<Policy> policy;
  try {
    policy = info->create(params);
  } catch (const std::exception& e) {
    throw InputError(OriginOf(name), name, std::string("the policy's factory threw: ") + e.what());
  } catch (...) {
    throw InputError(OriginOf(name), name, "the policy's factory threw something that is not a std::exception");
  }
  if (!policy) throw InputError(OriginOf(name), name, "the policy's factory returned no policy");
  return policy;
}

}  // namespace rummage
