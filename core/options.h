// An options struct's fields, listed once (as Drake's config structs name each field once in Serialize): the key a
// file spells, where the value lives in the struct, its type, its bounds and its meaning. Reading a JSON block,
// checking the bounds, every error's text and the options tables in docs/formats.md all come from that one list,
// so a key cannot be spelt one way in the parser and another in an error.
//
//   const OptionList<ShelfWorldOptions>& ShelfWorldOptions::Fields() {
//     static const OptionList<ShelfWorldOptions> list = OptionList<ShelfWorldOptions>().Number(
//         "look_cost", [](auto& o) -> auto& { return o.look_cost; }, Bounds::Closed(0, 1000), "", "what a look costs");
//     return list;
//   }
//   ShelfWorldOptions::Fields().Read(JsonField(block, "suite.json", "shelf"), &options);  // "shelf.look_cost: ..."
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/option_problem.h"
#include "core/json_io.h"

namespace rummage {

// Where a number may lie: inclusive ends unless open; allow_zero admits 0 as well (a "0 = the default" value).
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  bool allow_zero = false;

  static Bounds Closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  static Bounds OpenClosed(double lo, double hi) { return {lo, hi, true, false, false}; }
  static Bounds ClosedOpen(double lo, double hi) { return {lo, hi, false, true, false}; }
  static Bounds ZeroOr(double lo, double hi) { return {lo, hi, false, false, true}; }

  bool Contains(double v) const {
    if (allow_zero && v == 0.0) return true;
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  // "[16, 1920]", "(0, 60]", "0 or [0.3, 2]".
  std::string Text() const {
    const std::string zero = allow_zero ? "0 or " : "";
    if (!std::isfinite(max)) return zero + (min_open ? "> " : ">= ") + Number(min);
    return zero + (min_open ? "(" : "[") + Number(min) + ", " + Number(max) + (max_open ? ")" : "]");
  }
  // A value just outside, for tests of every field's refusal.
  double Outside() const {
    if (std::isfinite(max)) return max_open ? max : max + 1.0;
    return min_open ? min : min - 1.0;
  }

  // Whole numbers as integers ("1000000", not "1e+06"), others as the shortest usual form ("0.005").
  static std::string Number(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<int64_t>(v));
    std::ostringstream out;
    out << v;
    return out.str();
  }
};

template <typename Options>
class OptionList {
 public:
  struct Field {
    std::string key;      // as a file spells it
    std::string type;     // for the docs: "integer", "number", "string", "path", "object"
    std::string bounds;   // for the docs and errors: "[16, 1920]", "r, l or both", "" for none
    std::string meaning;  // one line, units included
    std::function<void(const JsonField&, Options&)> read;             // throws InputError naming the field
    std::function<std::optional<std::string>(const Options&)> check;  // what is wrong, if anything
    std::function<std::string(const Options&)> show;                  // the value as the docs show a default
    nlohmann::json outside;  // for tests: a value this field refuses, when read or when checked
    bool required = false;   // a block without it is refused (its default is never used)
  };

  // An int in bounds; unit (may be empty) words the error, e.g. "pixels".
  template <typename Get>
  OptionList& Int(const char* key, Get get, Bounds bounds, const char* unit, const char* meaning) {
    Field f = Base(key, "integer", bounds.Text() + Unit(unit), meaning);
    f.read = [get](const JsonField& field, Options& o) {
      const nlohmann::json& v = field.value();
      if (!v.is_number_integer()) field.Fail("expected an integer, got " + v.dump());
      const int64_t n = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t{INT64_MAX} ? INT64_MAX : v.get<int64_t>();
      if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max()) {
        field.Fail("integer too large: " + v.dump());
      }
      get(o) = static_cast<int>(n);
    };
    f.check = [get, bounds, key = std::string(key), unit = Unit(unit)](const Options& o) -> std::optional<std::string> {
      if (bounds.Contains(get(o))) return std::nullopt;
      return key + " must be " + Phrase(bounds) + unit;
    };
    f.show = [get](const Options& o) { return std::to_string(get(o)); };
    f.outside = static_cast<int64_t>(bounds.Outside());
    fields_.push_back(std::move(f));
    return *this;
  }

  // A finite double in bounds.
  template <typename Get>
  OptionList& Number(const char* key, Get get, Bounds bounds, const char* unit, const char* meaning) {
    Field f = Base(key, "number", bounds.Text() + Unit(unit), meaning);
    f.read = [get](const JsonField& field, Options& o) { get(o) = field.AsFiniteDouble(); };
    f.check = [get, bounds, key = std::string(key), unit = Unit(unit)](const Options& o) -> std::optional<std::string> {
      if (bounds.Contains(get(o))) return std::nullopt;
      return key + " must be " + Phrase(bounds) + unit;
    };
    f.show = [get](const Options& o) { return Bounds::Number(get(o)); };
    f.outside = bounds.Outside();
    fields_.push_back(std::move(f));
    return *this;
  }

  // A string, one of choices (any string when choices is empty).
  template <typename Get>
  OptionList& Text(const char* key, Get get, std::vector<std::string> choices, const char* meaning) {
    Field f = Base(key, "string", List(choices), meaning);
    f.read = [get](const JsonField& field, Options& o) { get(o) = field.AsString(); };
    f.check = [get, choices, key = std::string(key)](const Options& o) -> std::optional<std::string> {
      if (choices.empty()) return std::nullopt;
      for (const std::string& c : choices) {
        if (get(o) == c) return std::nullopt;
      }
      return key + " must be " + List(choices, true) + " (not \"" + get(o) + "\")";
    };
    f.show = [get](const Options& o) { return "\"" + get(o) + "\""; };
    if (!choices.empty()) f.outside = "no-such-" + std::string(key);
    fields_.push_back(std::move(f));
    return *this;
  }

  // An enum, spelt as its name table (core/enum_names.h) spells it.
  template <typename Get, typename Enum, std::size_t N>
  OptionList& Choice(const char* key, Get get, const EnumName<Enum> (&names)[N], const char* meaning) {
    Field f = Base(key, "string", NameListIn(names), meaning);
    f.read = [get, &names, key = std::string(key)](const JsonField& field, Options& o) {
      const std::string name = field.AsString();
      if (!ParseIn(names, name, &get(o))) field.Fail("unknown " + key + " \"" + name + "\" (" + NameListIn(names) + ")");
    };
    f.check = [](const Options&) -> std::optional<std::string> { return std::nullopt; };
    f.show = [get, &names](const Options& o) { return "\"" + std::string(NameIn(names, get(o))) + "\""; };
    f.outside = "no-such-" + std::string(key);
    fields_.push_back(std::move(f));
    return *this;
  }

  // Anything else (a path to check, a map): the caller gives the field whole; outside may stay null.
  OptionList& Custom(Field field) {
    if (!field.check) field.check = [](const Options&) -> std::optional<std::string> { return std::nullopt; };
    fields_.push_back(std::move(field));
    return *this;
  }

  // The field added last must be given (e.g. a suite's trials and seed).
  OptionList& Required() {
    fields_.back().required = true;
    return *this;
  }

  // A rule across fields (e.g. "robot_urdf and robot_extras go together"), checked after every field's own.
  OptionList& Rule(std::function<std::optional<OptionProblem>(const Options&)> rule) {
    rules_.push_back(std::move(rule));
    return *this;
  }

  const std::vector<Field>& fields() const { return fields_; }
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const Field& f : fields_) keys.push_back(f.key);
    return keys;
  }

  // The first problem, field by field in list order, then the rules; nullopt when the options are good.
  std::optional<OptionProblem> Problem(const Options& options) const {
    for (const Field& f : fields_) {
      if (std::optional<std::string> message = f.check(options)) return OptionProblem{f.key, *message};
    }
    for (const auto& rule : rules_) {
      if (std::optional<OptionProblem> problem = rule(options)) return problem;
    }
    return std::nullopt;
  }

  // Throws InputError(source, prefix + key, message) naming the key of the first problem. prefix: the block's path
  // in its file with a trailing dot ("mujoco."), or "".
  void Check(const Options& options, const std::string& source, const std::string& prefix) const {
    ThrowIfProblem(Problem(options), source, prefix);
  }

  // Reads the keys block has into *options (a key neither in the list nor in `also` is refused by name), then
  // checks them all. also: keys of the same block that its owner reads itself.
  void Read(const JsonField& block, Options* options, const std::vector<std::string>& also = {}) const {
    std::vector<std::string> keys = Keys();
    keys.insert(keys.end(), also.begin(), also.end());
    block.ExpectOnlyKeys(keys);
    for (const Field& f : fields_) {
      if (f.required || block.Has(f.key)) f.read(block[f.key], *options);  // a missing required key: "missing field"
    }
    Check(*options, block.source(), block.path().empty() ? "" : block.path() + ".");
  }

  // | key | type | default | allowed | meaning |, for docs/formats.md (tests keep the docs equal to it).
  std::string MarkdownTable() const {
    const Options defaults{};
    std::string table = "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
    for (const Field& f : fields_) {
      const std::string shown = f.required ? "required" : f.show ? "`" + f.show(defaults) + "`" : "";
      table += "| `" + f.key + "` | " + f.type + " | " + shown + " | " +
               f.bounds + " | " + f.meaning + " |\n";
    }
    return table;
  }

 private:
  static Field Base(const char* key, const char* type, std::string bounds, const char* meaning) {
    Field f;
    f.key = key;
    f.type = type;
    f.bounds = std::move(bounds);
    f.meaning = meaning;
    return f;
  }
  static std::string Unit(const char* unit) { return unit != nullptr && *unit != '\0' ? std::string(" ") + unit : ""; }
  static std::string Phrase(const Bounds& bounds) {
    if (!std::isfinite(bounds.max)) {
      return std::string(bounds.min_open ? "greater than " : "at least ") + Bounds::Number(bounds.min);
    }
    return bounds.allow_zero ? bounds.Text() : "in " + bounds.Text();
  }
  // "r, l or both"; quoted: "\"r\", \"l\" or \"both\"".
  static std::string List(const std::vector<std::string>& choices, bool quoted = false) {
    std::string list;
    for (size_t i = 0; i < choices.size(); ++i) {
      if (i > 0) list += i + 1 == choices.size() ? " or " : ", ";
      list += quoted ? "\"" + choices[i] + "\"" : choices[i];
    }
    return list;
  }

  std::vector<Field> fields_;
  std::vector<std::function<std::optional<OptionProblem>(const Options&)>> rules_;
};

}  // namespace rummage
