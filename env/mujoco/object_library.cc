#include "env/mujoco/object_library.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <tinyxml.h>

#include "core/error.h"
#include "core/json_io.h"
#include "env/mujoco/physics_health.h"
#include "env/mujoco/mjcf_model.h"

namespace rummage {
namespace {

constexpr double kSizeTolerance = 0.001;    // metres, against the catalog
constexpr double kCentreTolerance = 1e-6;   // metres, of the bounding box's centre from the body origin
constexpr int kMaxXmlDepth = 64;            // element levels; an object asset needs four or five

// The deepest element nesting, by a plain scan that skips comments, CDATA, declarations and quoted values; both XML
// parsers that read an asset (TinyXML here, MuJoCo's) recurse once per level.
int XmlNestingDepth(const std::string& text) {
  int depth = 0, deepest = 0;
  size_t i = 0;
  const auto skip_past = [&](const char* end) {
    const size_t at = text.find(end, i);
    i = at == std::string::npos ? text.size() : at + std::char_traits<char>::length(end);
  };
  while (i < text.size()) {
    if (text[i] != '<') {
      ++i;
    } else if (text.compare(i, 4, "<!--") == 0) {
      i += 4;
      skip_past("-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i += 9;
      skip_past("]]>");
    } else if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      i += 2;
      skip_past(">");
    } else if (text.compare(i, 2, "</") == 0) {
      --depth;
      i += 2;
      skip_past(">");
    } else {
      // An opening tag: to its '>', outside quoted values; "/>" closes it at once.
      char quote = 0;
      bool self_closing = false;
      for (++i; i < text.size(); ++i) {
        const char c = text[i];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          self_closing = text[i - 1] == '/';
          ++i;
          break;
        }
      }
      if (!self_closing) deepest = std::max(deepest, ++depth);
    }
  }
  return deepest;
}

// Calls visit(name, value) for every attribute of every element of an MJCF text.
template <typename Visit>
void ForEachAttribute(const std::string& text, const std::string& file, Visit&& visit) {
  if (XmlNestingDepth(text) > kMaxXmlDepth) {
    throw InputError(file, "mjcf", "XML nested deeper than " + std::to_string(kMaxXmlDepth) + " levels");
  }
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error()) {
    throw InputError(file, "mjcf", fmt::format("not well-formed XML (line {}): {}", document.ErrorRow(), document.ErrorDesc()));
  }
  std::vector<const TiXmlElement*> open = {document.RootElement()};
  while (!open.empty()) {
    const TiXmlElement* element = open.back();
    open.pop_back();
    if (!element) continue;
    for (const TiXmlAttribute* a = element->FirstAttribute(); a; a = a->Next()) visit(a->Name(), a->Value());
    for (const TiXmlElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
      open.push_back(child);
    }
  }
}

}  // namespace

Eigen::Vector3d GeomHalfExtents(int type, const double* s, const Eigen::Vector4d& quat, const std::string& source,
                                const std::string& field) {
  const Eigen::Matrix3d r = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d axis = r.col(2);  // a cylinder's or capsule's axis in the parent frame
  switch (type) {
    case mjGEOM_BOX: return r.cwiseAbs() * Eigen::Vector3d(s[0], s[1], s[2]);
    case mjGEOM_SPHERE: return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE: return s[1] * axis.cwiseAbs() + Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CYLINDER: {
      // The end discs: radius r in the plane normal to the axis spans r * sqrt(1 - a_i^2) along axis i.
      const Eigen::Vector3d disc = (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      return s[1] * axis.cwiseAbs() + s[0] * disc;
    }
    case mjGEOM_ELLIPSOID: {
      const Eigen::Matrix3d scaled = r * Eigen::Vector3d(s[0], s[1], s[2]).asDiagonal();
      return scaled.rowwise().norm();
    }
    default:
      throw InputError(source, field, "only box, cylinder, capsule, sphere and ellipsoid geoms are supported in object assets");
  }
}


ObjectAsset LoadObjectAsset(const std::string& file, const ObjectType& type) {
  ObjectAsset asset;
  asset.file = file;
  asset.text = ReadTextFile(file);  // also the clear error for a missing file
  // MuJoCo's parser reads "nan" and "inf" as numbers and then, e.g., derives a mass from the density instead of the
  // one written: refuse numeric attribute values (all tokens numbers) with a non-finite one. The attributes are read
  // with TinyXML (the parser urdfdom brings), not a regex: libstdc++'s regex recurses per character and a long
  // comment overflowed the stack.
  ForEachAttribute(asset.text, file, [&file](const std::string& name, const std::string& value) {
    std::istringstream tokens(value);
    std::string token;
    bool numeric = true, finite = true, zero = true;
    while (numeric && tokens >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      numeric = end != token.c_str() && *end == '\0';
      finite &= std::isfinite(v);
      zero &= v == 0.0;
    }
    if (numeric && !finite) throw InputError(file, name, "a non-finite number (" + value + ")");
    // MuJoCo renders a geom with a zero quaternion nowhere (it is never detected) instead of refusing it.
    if (numeric && zero && name == "quat") throw InputError(file, "quat", "a zero quaternion (" + value + ") has no orientation");
  });
  char error[1024] = {};
  InstallMujocoHandlers();
  MjModelPtr model(mj_loadXML(file.c_str(), nullptr, error, sizeof(error)));
  if (!model) throw InputError(file, "mjcf", std::string("MuJoCo cannot compile it: ") + error);
  const mjModel* m = model.get();
  if (m->nbody != 2) throw InputError(file, "worldbody", fmt::format("expected exactly one body, found {}", m->nbody - 1));
  if (m->body_jntnum[1] != 1 || m->jnt_type[m->body_jntadr[1]] != mjJNT_FREE) {
    throw InputError(file, "body", "the body needs exactly one joint, a <freejoint/>");
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 1) throw InputError(file, fmt::format("geom {}", g), "every geom must belong to the body");
    AssetGeom geom;
    geom.type = m->geom_type[g];
    for (int k = 0; k < 3; ++k) geom.size[static_cast<size_t>(k)] = m->geom_size[3 * g + k];
    geom.pos = Eigen::Vector3d(m->geom_pos + 3 * g);
    geom.quat = Eigen::Vector4d(m->geom_quat + 4 * g);
    for (int k = 0; k < 3; ++k) geom.friction[static_cast<size_t>(k)] = m->geom_friction[3 * g + k];
    const int material = m->geom_matid[g];
    for (int k = 0; k < 4; ++k) {
      geom.rgba[static_cast<size_t>(k)] = material >= 0 ? m->mat_rgba[4 * material + k] : m->geom_rgba[4 * g + k];
    }
    if (m->geom_contype[g] == 0 || m->geom_conaffinity[g] == 0) {
      throw InputError(file, fmt::format("geom {}", g), "visual-only geoms (contype or conaffinity 0) are not supported");
    }
    if (!(geom.friction[0] >= 0.1 && geom.friction[0] <= 2.0)) {
      throw InputError(file, fmt::format("geom {}.friction", g),
                       fmt::format("sliding friction {} is implausible (expected 0.1 to 2)", geom.friction[0]));
    }
    const Eigen::Vector3d half = GeomHalfExtents(geom.type, m->geom_size + 3 * g, geom.quat, file, fmt::format("geom {}", g));
    lo = lo.cwiseMin(geom.pos - half);
    hi = hi.cwiseMax(geom.pos + half);
    asset.geoms.push_back(geom);
  }
  if (asset.geoms.empty()) throw InputError(file, "body", "the body has no geom");
  asset.extent = hi - lo;
  const Eigen::Vector3d expected = type.shape == Shape::kCylinder
                                       ? Eigen::Vector3d(type.size[0], type.size[0], type.size[2])
                                       : Eigen::Vector3d(type.size[0], type.size[1], type.size[2]);
  if ((asset.extent - expected).cwiseAbs().maxCoeff() > kSizeTolerance) {
    throw InputError(file, "geom",
                     fmt::format("bounding box {:.4f} x {:.4f} x {:.4f} m differs from catalog type '{}' ({} x {} x {} m)",
                                 asset.extent.x(), asset.extent.y(), asset.extent.z(), type.name, expected.x(),
                                 expected.y(), expected.z()));
  }
  if ((0.5 * (lo + hi)).cwiseAbs().maxCoeff() > kCentreTolerance) {
    throw InputError(file, "geom", "the bounding box must be centred on the body origin");
  }
  asset.mass = m->body_mass[1];
  const double density = asset.mass / asset.extent.prod();
  if (!(asset.mass >= 0.01 && asset.mass <= 20.0 && density >= 20.0 && density <= 8000.0)) {
    throw InputError(file, "mass",
                     fmt::format("{:.3f} kg (mean density {:.0f} kg/m^3) is implausible for a kitchen object",
                                 asset.mass, density));
  }
  asset.inertia = Eigen::Vector3d(m->body_inertia + 3);
  asset.com = Eigen::Vector3d(m->body_ipos + 3);
  asset.inertia_quat = Eigen::Vector4d(m->body_iquat + 4);
  return asset;
}

ObjectLibrary ObjectLibrary::Load(const Catalog& catalog, const std::string& catalog_source) {
  ObjectLibrary library;
  for (size_t i = 0; i < catalog.size(); ++i) {
    const ObjectType& type = catalog.type(i);
    if (type.mjcf.empty()) {
      throw InputError(catalog_source, fmt::format("types[{}].mjcf", i),
                       "type '" + type.name + "' has no MJCF asset, which the MuJoCo world needs");
    }
    if (!std::filesystem::is_regular_file(type.mjcf)) {
      throw InputError(catalog_source, fmt::format("types[{}].mjcf", i), "no such file " + type.mjcf);
    }
    library.assets_.push_back(LoadObjectAsset(type.mjcf, type));
  }
  return library;
}

}  // namespace rummage
