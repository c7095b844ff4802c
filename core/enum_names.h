// A closed enum's spellings (in files, suites and records), listed once beside the enum as {value, name} pairs;
// the name, the parse and the list for an error message all read that one table.
//
//   constexpr EnumName<CostModel> kCostModelNames[] = {{CostModel::kUnit, "unit"}, {CostModel::kVolume, "volume"}};
//   NameIn(kCostModelNames, model);            // "unit"
//   ParseIn(kCostModelNames, "volume", &model);  // true
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rummage {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// The value's name; "unknown" for a value missing from the table (a programmer's error, tested per table).
template <typename Enum, std::size_t N>
constexpr const char* NameIn(const EnumName<Enum> (&names)[N], Enum value) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

// false, leaving *value alone, for a name not in the table.
template <typename Enum, std::size_t N>
bool ParseIn(const EnumName<Enum> (&names)[N], std::string_view name, Enum* value) {
  for (const EnumName<Enum>& entry : names) {
    if (name == entry.name) {
      *value = entry.value;
      return true;
    }
  }
  return false;
}

// "a, b or c": the names for an error message.
template <typename Enum, std::size_t N>
std::string NameListIn(const EnumName<Enum> (&names)[N]) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) list += i + 1 == N ? " or " : ", ";
    list += names[i].name;
  }
  return list;
}

}  // namespace rummage
