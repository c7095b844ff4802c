// Reading JSON input with errors that name the file and the field.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/error.h"

namespace rummage {

// Input files (catalogs, priors, suites, domains, models) are refused beyond this size.
constexpr size_t kMaxInputFileBytes = size_t{64} << 20;

// The whole file; throws InputError(path, "", "cannot open ...") or when it exceeds kMaxInputFileBytes.
std::string ReadTextFile(const std::string& path);
// Deeper nesting of arrays and objects is refused (nlohmann's recursive destructor would exhaust the stack).
constexpr int kMaxJsonDepth = 256;

// Parses a JSON file; throws InputError naming the file (missing, unreadable, malformed with line/column, nested
// deeper than kMaxJsonDepth).
nlohmann::json ReadJsonFile(const std::string& path);
// The same for text from elsewhere; source names it in errors.
nlohmann::json ParseJsonText(const std::string& text, const std::string& source);

// A JSON value plus where it came from, so every accessor can report "file: field: problem".
class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string source, std::string path = "")
      : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }

  bool Has(const std::string& key) const;
  JsonField operator[](const std::string& key) const;  // throws if missing or not an object
  JsonField operator[](size_t index) const;            // throws if out of range or not an array
  size_t Size() const;                                 // array or object size; throws otherwise

  void ExpectObject() const;
  void ExpectArray() const;
  // Refuses keys outside `known`, so a misspelt option is an error instead of a silent default.
  void ExpectOnlyKeys(const std::vector<std::string>& known) const;
  std::string AsString() const;
  bool AsBool() const;
  double AsFiniteDouble() const;
  double AsPositiveDouble() const;
  int64_t AsNonNegativeInt() const;
  int AsNonNegativeInt32() const;  // a non-negative integer that fits in an int (bounds: the options' Problem())
  uint64_t AsUint64() const;  // any non-negative integer up to 2^64 - 1 (seeds)
  std::vector<double> AsFiniteDoubles(size_t expected_size) const;  // expected_size 0 = any size

  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

}  // namespace rummage
