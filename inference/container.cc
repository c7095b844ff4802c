#include "inference/container.h"

#include <cmath>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

constexpr int kMaxCellsPerAxis = 1 << 30;  // far beyond Problem()'s limits, far below INT_MAX

}  // namespace

std::array<int, 3> ContainerGeometry::Cells() const {
  std::array<int, 3> cells{};
  for (int k = 0; k < 3; ++k) {
    // Saturated: a size of 1e54 metres would overflow an int (undefined), and Problem() refuses it as too many cells.
    const double n = std::floor(interior[k] / resolution + 1e-6);
    cells[k] = !(n >= 0.0) ? 0 : n >= kMaxCellsPerAxis ? kMaxCellsPerAxis : static_cast<int>(n);
  }
  return cells;
}

std::optional<OptionProblem> ContainerGeometry::Problem() const {
  for (int k = 0; k < 3; ++k) {
    if (!(interior[k] > 0.0) || !std::isfinite(interior[k])) {
      return OptionProblem{"interior", "interior sizes must be positive finite numbers of metres"};
    }
  }
  if (!(resolution >= 0.001 && resolution <= 0.5)) {
    return OptionProblem{"resolution", "resolution must be in [0.001, 0.5] metres"};
  }
  const std::array<int, 3> cells = Cells();
  for (int k = 0; k < 3; ++k) {
    if (cells[k] < 1) return OptionProblem{"interior", "interior is smaller than one cell of the resolution"};
  }
  if (cells[0] > 512 || cells[1] > 1024 || cells[2] > 1024) {
    return OptionProblem{"interior", "too many cells (at most 512 across, 1024 deep and 1024 high): use a coarser resolution"};
  }
  return std::nullopt;
}

namespace {

Box3 ReadBox(const JsonField& field) {
  const std::vector<double> v = field.AsFiniteDoubles(6);
  Box3 box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  if (box.IsEmpty()) field.Fail("expected [xmin, ymin, zmin, xmax, ymax, zmax] with max > min on every axis");
  return box;
}

}  // namespace

ContainerDescription ContainerDescription::FromJson(const nlohmann::json& json, const std::string& source) {
  return FromJson(JsonField(json, source));
}

ContainerDescription ContainerDescription::FromJson(const JsonField& root) {
  root.ExpectOnlyKeys({"description", "name", "interior", "resolution", "known_free", "known_occupied"});
  ContainerDescription description;
  description.geometry.name = root["name"].AsString();
  const JsonField interior = root["interior"];
  const std::vector<double> size = interior.AsFiniteDoubles(3);
  for (int k = 0; k < 3; ++k) {
    if (!(size[k] > 0.0)) interior[static_cast<size_t>(k)].Fail("expected a positive size in metres");
    description.geometry.interior[k] = size[k];
  }
  if (root.Has("resolution")) {
    const JsonField resolution = root["resolution"];
    description.geometry.resolution = resolution.AsPositiveDouble();
    if (description.geometry.resolution < 0.001 || description.geometry.resolution > 0.5) {
      resolution.Fail("expected a resolution in [0.001, 0.5] metres");
    }
  }
  if (const std::optional<OptionProblem> problem = description.geometry.Problem()) interior.Fail(problem->message);
  for (const char* key : {"known_free", "known_occupied"}) {
    if (!root.Has(key)) continue;
    const JsonField list = root[key];
    list.ExpectArray();
    for (size_t i = 0; i < list.Size(); ++i) {
      const Box3 box = ReadBox(list[i]);
      if (!description.geometry.InteriorBox().Overlaps(box)) list[i].Fail("box lies outside the container interior");
      (std::string(key) == "known_free" ? description.known_free : description.known_occupied).push_back(box);
    }
  }
  return description;
}

ContainerDescription ContainerDescription::Load(const std::string& path) {
  return FromJson(ReadJsonFile(path), path);
}

}  // namespace rummage
