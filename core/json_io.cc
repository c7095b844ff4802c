#include "core/json_io.h"

#include <algorithm>
#include <limits>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rummage {

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file for reading");
  // Read in chunks up to the limit, so that /dev/zero or a huge file is refused instead of filling memory.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) {
      throw InputError(path, "", "larger than the " + std::to_string(kMaxInputFileBytes >> 20) + " MiB input limit");
    }
  }
  if (in.bad()) throw InputError(path, "", "read error");
  return text;
}

nlohmann::json ReadJsonFile(const std::string& path) { return ParseJsonText(ReadTextFile(path), path); }

nlohmann::json ParseJsonText(const std::string& text, const std::string& source) {
  // Depth first, outside strings, before the parser builds anything.
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw InputError(source, "", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow (1e400), bad UTF-8
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(source, "", "malformed JSON (" + (pos == std::string::npos ? what : what.substr(pos)) + ")");
  }
}

bool JsonField::Has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

JsonField JsonField::operator[](const std::string& key) const {
  ExpectObject();
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!value_->contains(key)) throw InputError(source_, child, "missing field");
  return JsonField(value_->at(key), source_, child);
}

JsonField JsonField::operator[](size_t index) const {
  ExpectArray();
  const std::string child = path_ + "[" + std::to_string(index) + "]";
  if (index >= value_->size()) throw InputError(source_, child, "index out of range");
  return JsonField(value_->at(index), source_, child);
}

size_t JsonField::Size() const {
  if (!value_->is_array() && !value_->is_object()) Fail("expected an array or an object");
  return value_->size();
}

void JsonField::ExpectObject() const {
  if (!value_->is_object()) Fail("expected an object, got " + std::string(value_->type_name()));
}

void JsonField::ExpectArray() const {
  if (!value_->is_array()) Fail("expected an array, got " + std::string(value_->type_name()));
}

void JsonField::ExpectOnlyKeys(const std::vector<std::string>& known) const {
  ExpectObject();
  for (const auto& [key, value] : value_->items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) Fail("unknown field '" + key + "'");
  }
}

bool JsonField::AsBool() const {
  if (!value_->is_boolean()) Fail("expected true or false, got " + value_->dump());
  return value_->get<bool>();
}

std::string JsonField::AsString() const {
  if (!value_->is_string()) Fail("expected a string, got " + std::string(value_->type_name()));
  return value_->get<std::string>();
}

double JsonField::AsFiniteDouble() const {
  if (!value_->is_number()) Fail("expected a number, got " + std::string(value_->type_name()));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) Fail("expected a finite number");
  return v;
}

double JsonField::AsPositiveDouble() const {
  const double v = AsFiniteDouble();
  if (!(v > 0.0)) Fail("expected a positive number, got " + value_->dump());
  return v;
}

int64_t JsonField::AsNonNegativeInt() const {
  if (!value_->is_number_integer() && !value_->is_number_unsigned()) {
    Fail("expected a non-negative integer, got " + value_->dump());
  }
  const int64_t v = value_->get<int64_t>();
  if (v < 0) Fail("expected a non-negative integer, got " + value_->dump());
  return v;
}

int JsonField::AsNonNegativeInt32() const {
  const int64_t v = AsNonNegativeInt();
  if (v > std::numeric_limits<int>::max()) Fail("integer too large: " + value_->dump());
  return static_cast<int>(v);
}

uint64_t JsonField::AsUint64() const {
  if (value_->is_number_unsigned()) return value_->get<uint64_t>();
  return static_cast<uint64_t>(AsNonNegativeInt());
}

std::vector<double> JsonField::AsFiniteDoubles(size_t expected_size) const {
  ExpectArray();
  if (expected_size != 0 && value_->size() != expected_size) {
    Fail("expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(value_->size()));
  }
  std::vector<double> out;
  out.reserve(value_->size());
  for (size_t i = 0; i < value_->size(); ++i) out.push_back((*this)[i].AsFiniteDouble());
  return out;
}

void JsonField::Fail(const std::string& problem) const { throw InputError(source_, path_, problem); }

}  // namespace rummage
