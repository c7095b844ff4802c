#include "inference/catalog.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {

const char* ShapeName(Shape shape) { return shape == Shape::kBox ? "box" : "cylinder"; }

Catalog Catalog::FromJson(const nlohmann::json& json, const std::string& source) {
  const JsonField root(json, source);
  root.ExpectOnlyKeys({"description", "types"});
  const JsonField list = root["types"];
  list.ExpectArray();
  if (list.Size() == 0) list.Fail("expected at least one object type");
  if (list.Size() > kMaxTypes) list.Fail("more than " + std::to_string(kMaxTypes) + " object types");
  Catalog catalog;
  for (size_t i = 0; i < list.Size(); ++i) {
    const JsonField entry = list[i];
    entry.ExpectOnlyKeys({"name", "shape", "size", "color", "mjcf"});
    ObjectType type;
    type.name = entry["name"].AsString();
    if (type.name.empty()) entry["name"].Fail("expected a non-empty name");
    if (type.name.find_first_of(",= \t") != std::string::npos) {
      entry["name"].Fail("a type name may not contain ',', '=' or spaces");
    }
    if (catalog.Find(type.name)) entry["name"].Fail("duplicate object type '" + type.name + "'");
    const std::string shape = entry["shape"].AsString();
    if (shape == "box") {
      type.shape = Shape::kBox;
    } else if (shape == "cylinder") {
      type.shape = Shape::kCylinder;
    } else {
      entry["shape"].Fail("unknown shape '" + shape + "' (expected \"box\" or \"cylinder\")");
    }
    const JsonField size = entry["size"];
    const std::vector<double> values = size.AsFiniteDoubles(3);
    for (size_t k = 0; k < 3; ++k) {
      if (!(values[k] > 0.0 && values[k] <= kMaxSize)) size[k].Fail("expected a size in (0, 5] metres");
      type.size[k] = values[k];
    }
    if (type.shape == Shape::kCylinder && std::abs(type.size[0] - type.size[1]) > 1e-9) {
      size.Fail("a cylinder's size[0] and size[1] are its diameter and must be equal");
    }
    if (entry.Has("color")) {
      const JsonField color = entry["color"];
      const std::vector<double> rgb = color.AsFiniteDoubles(3);
      for (size_t k = 0; k < 3; ++k) {
        if (rgb[k] < 0.0 || rgb[k] > 1.0) color[k].Fail("expected a colour component in [0, 1]");
        type.color[k] = rgb[k];
      }
    } else {
      entry["color"];  // throws "missing field"
    }
    if (entry.Has("mjcf")) {
      const std::filesystem::path asset = entry["mjcf"].AsString();
      if (asset.empty()) entry["mjcf"].Fail("expected a file path");
      // Longer names fail inside the file system with an error that names no field.
      if (asset.string().size() > 4096) entry["mjcf"].Fail("path longer than 4096 characters");
      for (const auto& part : asset) {
        if (part.string().size() > 255) entry["mjcf"].Fail("a path component longer than 255 characters");
      }
      type.mjcf = asset.is_absolute() ? asset.string() : (std::filesystem::path(source).parent_path() / asset).string();
      type.mjcf_as_written = asset.string();
    }
    catalog.types_.push_back(type);
  }
  return catalog;
}

Catalog Catalog::Load(const std::string& path) { return FromJson(ReadJsonFile(path), path); }

nlohmann::json Catalog::ToJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const ObjectType& t : types_) {
    nlohmann::json entry = {{"name", t.name}, {"shape", ShapeName(t.shape)}, {"size", t.size}, {"color", t.color}};
    if (!t.mjcf_as_written.empty()) entry["mjcf"] = t.mjcf_as_written;
    list.push_back(entry);
  }
  return {{"types", list}};
}

std::optional<size_t> Catalog::Find(const std::string& name) const {
  for (size_t i = 0; i < types_.size(); ++i) {
    if (types_[i].name == name) return i;
  }
  return std::nullopt;
}

size_t Catalog::IndexOf(const std::string& name, const std::string& source, const std::string& field) const {
  if (auto index = Find(name)) return *index;
  throw InputError(source, field, "unknown object type '" + name + "'");
}

}  // namespace rummage
