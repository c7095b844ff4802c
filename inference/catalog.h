// The universe of object types: name, template shape, bounding size and display colour.
#pragma once

#include <nlohmann/json.hpp>

#include "inference/limits.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rummage {

enum class Shape { kBox, kCylinder };

const char* ShapeName(Shape shape);

struct ObjectType {
  std::string name;
  Shape shape = Shape::kBox;
  // Bounding size in metres: x (width, across the opening), y (depth), z (height).
  // A cylinder's axis is vertical and its diameter is size[0] == size[1].
  std::array<double, 3> size = {0.0, 0.0, 0.0};
  std::array<double, 3> color = {0.5, 0.5, 0.5};  // RGB in [0, 1]
  // The type's MJCF asset (env/mujoco/object_library.h), resolved against the catalog file's folder; empty if the
  // catalog gives none (only the MuJoCo world needs one). mjcf_as_written is the path as the catalog gives it, which
  // ToJson writes back, so the catalog's JSON (and a suite's hash) does not depend on where it was read from.
  std::string mjcf, mjcf_as_written;
};

class Catalog {
 public:
  // Documented limits (docs/formats.md): a catalog beyond them is refused.
  static constexpr size_t kMaxTypes = kMaxObjectTypes;  // inference/limits.h
  static constexpr double kMaxSize = 5.0;    // metres, per side

  Catalog() = default;
  // Validates every entry; throws InputError (source names the file) on unknown shape, non-positive size,
  // bad colour or duplicate name. Relative "mjcf" paths are resolved against the folder of `source`.
  static Catalog FromJson(const nlohmann::json& json, const std::string& source);
  static Catalog Load(const std::string& path);

  nlohmann::json ToJson() const;

  size_t size() const { return types_.size(); }
  const ObjectType& type(size_t index) const { return types_.at(index); }
  const std::vector<ObjectType>& types() const { return types_; }
  std::optional<size_t> Find(const std::string& name) const;
  // Like Find but throws InputError(source, field, "unknown object type ...") when absent.
  size_t IndexOf(const std::string& name, const std::string& source, const std::string& field) const;

 private:
  std::vector<ObjectType> types_;
};

}  // namespace rummage
