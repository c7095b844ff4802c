// The object library: one MJCF asset per catalog type (models/objects/mjcf/<type>.xml, named by the catalog's
// "mjcf" field), compiled by MuJoCo itself so an asset that MuJoCo rejects is rejected here with its message.
//
// An asset is one body with a free joint and primitive geoms (box, cylinder, capsule, sphere, ellipsoid) in any
// pose. Its bounding box in the body frame must be centred on the body origin (within 1 micrometre: scenes place
// the body at its domain box's centre) and match the catalog's size within 1 mm, so the geometric world and the
// rendered world agree on every object's extent (up to the scenes' 1 mm clearance); its mass and sliding friction
// must be plausible for a kitchen object (mass 0.01-20 kg, mean density 20-8000 kg/m^3, friction 0.1-2). Scenes
// take each geom's type, size, pose, friction and colour (its material's, if it has one), and the body's mass and
// inertia; other geom attributes (condim, solref, margin, contype/conaffinity, ...) are not carried over, and
// assets that set contype or conaffinity to 0 are refused rather than silently made solid.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "inference/catalog.h"

namespace rummage {

struct AssetGeom {
  int type = 0;                            // mjtGeom
  std::array<double, 3> size = {};         // MuJoCo's size parameters
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // body frame
  Eigen::Vector4d quat = Eigen::Vector4d(1, 0, 0, 0);
  std::array<double, 3> friction = {};
  std::array<float, 4> rgba = {};
};

struct ObjectAsset {
  std::string file;
  std::string text;  // the file's contents (results depend on them)
  std::vector<AssetGeom> geoms;
  double mass = 0.0;                          // kg
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // principal moments, about the centre of mass
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // body frame
  Eigen::Vector4d inertia_quat = Eigen::Vector4d(1, 0, 0, 0);
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();   // bounding box size, body frame
};

class ObjectLibrary {
 public:
  ObjectLibrary() = default;
  // Loads the asset of every catalog type. Throws InputError(catalog_source, "types[i].mjcf", ...) for a type
  // without one and InputError(asset file, field, ...) for an asset MuJoCo rejects or that breaks a rule above.
  static ObjectLibrary Load(const Catalog& catalog, const std::string& catalog_source);

  const ObjectAsset& asset(int type) const { return assets_.at(static_cast<size_t>(type)); }
  size_t size() const { return assets_.size(); }

 private:
  std::vector<ObjectAsset> assets_;
};

// One asset file, checked against its catalog type.
ObjectAsset LoadObjectAsset(const std::string& file, const ObjectType& type);

// Half extents, along the parent frame's axes, of the tightest axis-aligned box around a primitive geom (mjtGeom
// type, MuJoCo size parameters) turned by the unit quaternion quat (w, x, y, z). Exact for every pose: a cylinder
// or capsule by its axis, an ellipsoid by its semi-axes. Throws InputError(source, field, ...) for other types.
Eigen::Vector3d GeomHalfExtents(int type, const double* size, const Eigen::Vector4d& quat, const std::string& source,
                                const std::string& field);

}  // namespace rummage
