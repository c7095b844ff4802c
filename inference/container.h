// A container's interior as the inference core sees it: a box with a front opening, discretised into cells.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/json_io.h"
#include "core/option_problem.h"

namespace rummage {

// Container frame: x across the opening (0 = left edge seen from the front), y from the opening (0) to the back
// wall (depth), z up from the floor. All lengths in metres.
struct ContainerGeometry {
  std::string name;
  std::array<double, 3> interior = {0.0, 0.0, 0.0};  // width, depth, height
  double resolution = 0.01;                            // cell edge length of the unobserved-space map

  // Cells per axis: floor(interior / resolution), so partial cells at the far walls are never used.
  std::array<int, 3> Cells() const;
  Box3 InteriorBox() const { return Box3{{0.0, 0.0, 0.0}, interior}; }
  // The first bad field ("interior" or "resolution"); none when a map of this container can be made.
  std::optional<OptionProblem> Problem() const;
};

// A container description with optional known space, as read from a container file (docs/formats.md).
struct ContainerDescription {
  ContainerGeometry geometry;
  std::vector<Box3> known_free;      // observed empty space
  std::vector<Box3> known_occupied;  // space taken by observed objects

  static ContainerDescription FromJson(const nlohmann::json& json, const std::string& source);
  // The same for a container inside another file (errors name its path there, e.g. containers[3].interior[1]).
  static ContainerDescription FromJson(const JsonField& root);
  static ContainerDescription Load(const std::string& path);
};

}  // namespace rummage
