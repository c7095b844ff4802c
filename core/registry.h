// Name -> entry, for the sets that grow at start-up: built-ins registered explicitly, then plugins. Each entry
// remembers who registered it ("built-in" or a plugin's file), so a clash names both sides. The policy and world
// registries (planners/policy_registry.h, env/world_registry.h) are this with their own checks.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace rummage {

// Info has a std::string name.
template <typename Info>
class Registry {
 public:
  // kind ("policy", "world") words the errors; hint (optional) ends the unknown-name error, e.g. how to add more.
  explicit Registry(std::string kind, std::string hint = "") : kind_(std::move(kind)), hint_(std::move(hint)) {}

  // Throws InputError(origin, info.name, "duplicate <kind> name (already registered by <who>)").
  void Add(Info info, const std::string& origin) {
    if (Find(info.name) != nullptr) {
      throw InputError(origin, info.name, "duplicate " + kind_ + " name (already registered by " +
                                              OriginOf(info.name) + ")");
    }
    entries_.push_back(std::move(info));
    origins_.push_back(origin);
  }

  const Info* Find(const std::string& name) const {
    for (const Info& info : entries_) {
      if (info.name == name) return &info;
    }
    return nullptr;
  }

  // Throws InputError(source, field, "unknown <kind> '<name>' (known: a, b); <hint>").
  const Info& Require(const std::string& name, const std::string& source, const std::string& field) const {
    if (const Info* info = Find(name)) return *info;
    std::string known;
    for (const Info& info : entries_) known += (known.empty() ? "" : ", ") + info.name;
    throw InputError(source, field,
                     "unknown " + kind_ + " '" + name + "' (known: " + known + ")" + (hint_.empty() ? "" : "; " + hint_));
  }

  // "built-in" or the plugin file that registered name; "nobody" for a name not registered.
  const std::string& OriginOf(const std::string& name) const {
    static const std::string kNobody = "nobody";
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i].name == name) return origins_[i];
    }
    return kNobody;
  }

  const std::vector<Info>& entries() const { return entries_; }

 private:
  std::string kind_, hint_;
  std::vector<Info> entries_;
  std::vector<std::string> origins_;  // parallel to entries_
};

}  // namespace rummage
