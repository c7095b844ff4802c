#include "env/mujoco/scene_mjcf.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace rummage {

const char* SceneArrangementName(SceneArrangement arrangement) { return NameIn(kSceneArrangementNames, arrangement); }

bool ParseSceneArrangement(const std::string& name, SceneArrangement* arrangement) {
  return ParseIn(kSceneArrangementNames, name, arrangement);
}

namespace {

// A cupboard's outside (walls, top and plinth down to `base`), and the side table's top, in the world.
Box3 CupboardBounds(const ContainerFrame& frame, const std::array<double, 3>& interior, double base) {
  const double t = kWallThickness;
  const Box3 local{{-t, 0.0, base - frame.origin.z()}, {interior[0] + t, interior[1] + t, interior[2] + t}};
  return frame.BoxToWorld(local);
}

Box3 SideTableBounds() {
  const double x0 = kFirstSlotX + 0.5 * kSlotPitch, x1 = kFirstSlotX - (kTableColumns - 0.5) * kSlotPitch;
  const double y0 = kFirstSlotY + 0.5 * kSlotPitch, y1 = kFirstSlotY - (kTableRows - 0.5) * kSlotPitch;
  return {{x1, y1, 0.0}, {x0, y0, kTableHeight}};
}

SceneLayout RowLayout(const Domain& domain, int shelves_per_unit, double floor_height) {
  SceneLayout layout;
  const size_t n = domain.containers.size(), k = static_cast<size_t>(std::max(1, shelves_per_unit));
  double x = 0.0;  // left edge of the next unit's widest interior
  for (size_t first = 0; first < n; first += k) {
    const size_t last = std::min(n, first + k);
    double width = 0.0;
    for (size_t c = first; c < last; ++c) width = std::max(width, domain.containers[c].interior[0]);
    double base = 0.0, floor = floor_height > 0.0 ? floor_height : k == 1 ? kInteriorFloorHeight : kShelfUnitFloorHeight;
    for (size_t c = first; c < last; ++c) {
      const auto& in = domain.containers[c].interior;
      layout.frames.push_back({Eigen::Vector3d(x + 0.5 * (width - in[0]), 0.0, floor), 0});
      layout.base_heights.push_back(base);
      base = floor + in[2] + kWallThickness;  // the top of this shelf's top board
      floor = base + kWallThickness;          // above the next shelf's own bottom board
    }
    x += width + 2 * kWallThickness + kCupboardGap;
  }
  return layout;
}

// N, S, E, W: the turn that makes each frame's +y point away from the origin, and that direction.
constexpr int kRingTurns[kMaxRingContainers] = {0, 2, 3, 1};

SceneLayout RingLayout(const Domain& domain, double floor_height, double radius) {
  const size_t n = domain.containers.size();
  if (n > static_cast<size_t>(kMaxRingContainers)) {
    throw InputError("scene layout", "layout", "a ring holds at most 4 cupboards (N, S, E, W), not " + std::to_string(n));
  }
  SceneLayout layout;
  const double floor = floor_height > 0.0 ? floor_height : kInteriorFloorHeight;
  for (size_t c = 0; c < n; ++c) {
    const auto& in = domain.containers[c].interior;
    ContainerFrame frame;
    frame.quarter_turns = kRingTurns[c];
    // The opening's middle at `radius` along the frame's +y from the origin: the corner is half a width to its side.
    const Eigen::Vector3d inward = frame.DirectionToWorld(Eigen::Vector3d::UnitY());
    const Eigen::Vector3d across = frame.DirectionToWorld(Eigen::Vector3d::UnitX());
    frame.origin = radius * inward - 0.5 * in[0] * across + Eigen::Vector3d(0.0, 0.0, floor);
    layout.frames.push_back(frame);
    layout.base_heights.push_back(0.0);
  }
  // The cupboards, walls and all, must not overlap each other nor the side table.
  const Box3 table = SideTableBounds();
  for (size_t c = 0; c < n; ++c) {
    const Box3 a = CupboardBounds(layout.frames[c], domain.containers[c].interior, 0.0);
    const auto fail = [&](const std::string& what) {
      throw InputError("scene layout", "stand_off",
                       "in a ring of radius " + std::to_string(radius) + " m cupboard " + std::to_string(c) +
                           " would overlap " + what + ": the cupboards are too wide for the ring");
    };
    if (a.Overlaps(table)) fail("the side table");
    for (size_t b = 0; b < c; ++b) {
      if (a.Overlaps(CupboardBounds(layout.frames[b], domain.containers[b].interior, 0.0))) fail("cupboard " + std::to_string(b));
    }
  }
  return layout;
}

}  // namespace

SceneLayout LayoutScene(const Domain& domain, const LayoutOptions& options) {
  if (options.arrangement == SceneArrangement::kRow) return RowLayout(domain, options.shelves_per_unit, options.floor_height);
  if (options.shelves_per_unit != 1) {
    throw InputError("scene layout", "shelves_per_unit", "a ring has cupboards, not shelf units (shelves_per_unit 1)");
  }
  return RingLayout(domain, options.floor_height, options.ring_radius);
}

namespace {

// The text between <tag> and </tag> in an MJCF document, or "" if absent.
std::string Section(const std::string& xml, const std::string& tag) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const size_t start = xml.find(open), end = xml.rfind(close);
  if (start == std::string::npos || end == std::string::npos || end < start) return "";
  return xml.substr(start + open.size(), end - start - open.size());
}

std::string NonColliding(std::string text) {
  for (size_t at = text.find("<geom "); at != std::string::npos; at = text.find("<geom ", at + 1)) {
    text.insert(at + 6, "contype=\"0\" conaffinity=\"0\" ");
  }
  return text;
}

// A cupboard: a plinth from `base` up to the interior floor, back wall, side walls and top, open at the front (the
// frame's -y); and a camera in front of the opening looking straight in (the frame's +y), its x axis the frame's.
// Panels are laid out in the frame and placed in the world (a quarter turn swaps a panel's x and y sizes).
std::string CupboardMjcf(int c, const std::array<double, 3>& in, const ContainerFrame& frame, double base) {
  const double t = kWallThickness, hw = in[0] / 2, hd = in[1] / 2, hh = in[2] / 2;
  const double floor = frame.origin.z(), bottom = base - floor;  // heights in the frame
  const auto panel = [&](const char* part, double x, double y, double z, double sx, double sy, double sz) {
    const Eigen::Vector3d p = frame.ToWorld({x, y, z});
    if (frame.quarter_turns % 2 == 1) std::swap(sx, sy);
    return fmt::format("      <geom name=\"cupboard_{}_{}\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" material=\"wood\"/>\n",
                       c, part, p.x(), p.y(), p.z(), sx, sy, sz);
  };
  std::string xml = fmt::format("    <body name=\"cupboard_{}\">\n", c);
  xml += panel("plinth", hw, hd + t / 2, 0.5 * bottom, hw + t, hd + t / 2, -0.5 * bottom);
  xml += panel("back", hw, in[1] + t / 2, hh, hw + t, t / 2, hh);
  xml += panel("left", -t / 2, hd, hh, t / 2, hd, hh);
  xml += panel("right", in[0] + t / 2, hd, hh, t / 2, hd, hh);
  xml += panel("top", hw, hd + t / 2, in[2] + t / 2, hw + t, hd + t / 2, t / 2);
  xml += "    </body>\n";
  const Eigen::Vector3d eye = frame.ToWorld({hw, -0.8, hh}), x_axis = frame.DirectionToWorld(Eigen::Vector3d::UnitX());
  xml += fmt::format("    <camera name=\"look_{}\" pos=\"{} {} {}\" xyaxes=\"{} {} 0 0 0 1\" fovy=\"45\"/>\n", c, eye.x(),
                     eye.y(), eye.z(), x_axis.x(), x_axis.y());
  return xml;
}

// The side table removed objects are put down on, left of the cupboard row and clear of the robot's stand.
std::string SideTableMjcf() {
  const Box3 b = SideTableBounds();
  const double t = 0.03, cx = 0.5 * (b.min[0] + b.max[0]), cy = 0.5 * (b.min[1] + b.max[1]);
  const double hx = 0.5 * (b.max[0] - b.min[0]), hy = 0.5 * (b.max[1] - b.min[1]);
  return fmt::format(
      "    <body name=\"side_table\">\n"
      "      <geom name=\"side_table_top\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" material=\"wood\"/>\n"
      "      <geom name=\"side_table_base\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" material=\"wood\"/>\n"
      "    </body>\n",
      cx, cy, kTableHeight - t / 2, hx, hy, t / 2, cx, cy, 0.5 * (kTableHeight - t), hx - 0.1, hy - 0.1,
      0.5 * (kTableHeight - t));
}

// One domain object from its asset (see DomainToMjcf's comment for the scaling and the turn), placed in its
// container's frame.
std::string ObjectMjcf(size_t id, const DomainObject& object, const ObjectAsset& asset, const ContainerFrame& frame) {
  const Box3& b = object.box;
  const double bx = b.max[0] - b.min[0], by = b.max[1] - b.min[1];
  const bool turned = std::abs(bx - asset.extent.y()) + 1e-9 < std::abs(bx - asset.extent.x());
  const double scale = std::min((bx - kClearance) / (turned ? asset.extent.y() : asset.extent.x()),
                                (by - kClearance) / (turned ? asset.extent.x() : asset.extent.y()));
  const Eigen::Vector3d centre = frame.ToWorld({0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]),
                                                b.min[2] + 0.5 * scale * asset.extent.z()});
  // The body's quarter turns about z: the asset's own (turned) and the container's.
  static const char* const kQuarterTurnQuats[] = {"1 0 0 0", "0.7071067811865476 0 0 0.7071067811865476", "0 0 0 1",
                                                  "0.7071067811865476 0 0 -0.7071067811865476"};
  const auto v3 = [](const Eigen::Vector3d& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); };
  const auto v4 = [](const Eigen::Vector4d& v) { return fmt::format("{} {} {} {}", v[0], v[1], v[2], v[3]); };
  std::string xml = fmt::format("    <body name=\"object_{}\" pos=\"{}\" quat=\"{}\">\n      <freejoint/>\n", id,
                                v3(centre), kQuarterTurnQuats[(frame.quarter_turns + (turned ? 1 : 0)) & 3]);
  xml += fmt::format("      <inertial pos=\"{}\" quat=\"{}\" mass=\"{}\" diaginertia=\"{}\"/>\n", v3(scale * asset.com),
                     v4(asset.inertia_quat), asset.mass, v3(scale * scale * asset.inertia));
  static const char* const kTypeNames[] = {"plane", "hfield", "sphere", "capsule", "ellipsoid", "cylinder", "box"};
  for (size_t k = 0; k < asset.geoms.size(); ++k) {
    const AssetGeom& g = asset.geoms[k];
    xml += fmt::format(
        "      <geom name=\"object_{}_{}\" type=\"{}\" size=\"{} {} {}\" pos=\"{}\" quat=\"{}\" friction=\"{} {} {}\" "
        "rgba=\"{} {} {} {}\"/>\n",
        id, k, kTypeNames[g.type], scale * g.size[0], scale * g.size[1], scale * g.size[2], v3(scale * g.pos),
        v4(g.quat), g.friction[0], g.friction[1], g.friction[2], g.rgba[0], g.rgba[1], g.rgba[2], g.rgba[3]);
  }
  return xml + "    </body>\n";
}

}  // namespace

Eigen::Vector3d SideTableSlot(int k) {
  const int column = k % kTableColumns, row = k / kTableColumns;
  // Past the table's last row, slots continue on the floor behind it.
  const double y = kFirstSlotY - kSlotPitch * (row < kTableRows ? row : row + 1);
  return {kFirstSlotX - kSlotPitch * column, y, row < kTableRows ? kTableHeight : 0.0};
}

namespace {

// MuJoCo 2.2's default stack is 5 (njmax + nv)^2 numbers: 0.8 GB for a shelf-unit scene, allocated (twice: the
// compiler makes an mjData too) for every world. Measured (mujoco-pr2 and mujoco-pr2-shelves suites, njmax then
// 40 per (object + 10)): peak use 0.71 njmax nv = 28 (objects + 10) nv numbers, with 16 (objects + 10) constraint
// rows in use. 2 njmax nv (48 (objects + 10) nv) leaves room for a full njmax.
size_t StackSize(size_t njmax, const Domain& domain, const std::string& robot_mjcf) {
  size_t robot_dofs = 6;  // and a margin
  for (size_t at = robot_mjcf.find("<joint"); at != std::string::npos; at = robot_mjcf.find("<joint", at + 6)) ++robot_dofs;
  const size_t nv = 6 * domain.objects.size() + robot_dofs;
  return std::max<size_t>(1000000, 2 * njmax * nv + 2 * nv * nv);
}

constexpr size_t kCompileRows = 64;  // constraint rows and contacts while compiling or only rendering

}  // namespace

SceneSizes PhysicsSizes(const Domain& domain, const SceneOptions& options) {
  // Constraint rows: the suites' scenes peak at 16 per (object + 10) (mujoco-pr2, mujoco-pr2-shelves); MuJoCo 2.2
  // allocates and clears njmax^2 numbers per mjData (efc_AR), so room to spare costs set-up time quadratically.
  SceneSizes sizes;
  sizes.njmax = 24 * (domain.objects.size() + 10);
  // MuJoCo 2.2 preallocates contacts; a cupboard row of some fifty objects needs far more than the defaults.
  sizes.nconmax = options.max_contacts > 0 ? static_cast<size_t>(options.max_contacts) : 10 * (domain.objects.size() + 10);
  sizes.nstack = StackSize(sizes.njmax, domain, options.robot_mjcf);
  return sizes;
}

SceneSizes CompileSizes(const Domain& domain, const SceneOptions& options) {
  // The stack stays: the compiler needs much of it, and mj_makeData does not clear it (untouched pages cost nothing).
  return {kCompileRows, kCompileRows, PhysicsSizes(domain, options).nstack};
}

namespace {

// What every scene starts with: the compiler's and the physics' settings, the defaults, the light and the floor.
// The robot-only model (RobotKinematicsMjcf) shares it, so its robot compiles as the scene's does.
std::string SceneHead(const SceneSizes& sizes, const SceneOptions& options) {
  return fmt::format(
      "<mujoco model=\"rummage-domain\">\n"
      "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
      "  <option timestep=\"0.002\"/>\n"
      "  <size njmax=\"{}\" nconmax=\"{}\" nstack=\"{}\"/>\n"
      "  <visual><global offwidth=\"{}\" offheight=\"{}\"/><map znear=\"0.01\" zfar=\"50\"/></visual>\n"
      "  <asset><material name=\"wood\" rgba=\"0.6 0.45 0.3 1\"/>\n"
      "    <texture type=\"skybox\" builtin=\"gradient\" rgb1=\"0.85 0.88 0.92\" rgb2=\"0.55 0.58 0.65\" width=\"32\" height=\"32\"/></asset>\n"
      "  <default><geom friction=\"0.8 0.01 0.001\" condim=\"4\" solref=\"0.005 1\"/></default>\n"
      "  <worldbody>\n"
      "    <light pos=\"0 -2 3\" dir=\"0 0.5 -1\" directional=\"true\"/>\n"
      "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" rgba=\"0.8 0.8 0.8 1\"/>\n",
      sizes.njmax, sizes.nconmax, sizes.nstack,
      options.offscreen_width,
      options.offscreen_height);
}

// The robot's bodies, and its actuators, as the scene has them.
std::string RobotMjcf(const SceneOptions& options) {
  return NonColliding(Section(options.robot_mjcf, "worldbody"));
}
std::string RobotActuatorsMjcf(const SceneOptions& options) {
  return "  <actuator>" + Section(options.robot_mjcf, "actuator") + "  </actuator>\n";
}

}  // namespace

std::string RobotKinematicsMjcf(const SceneOptions& options) {
  if (options.robot_mjcf.empty()) throw std::invalid_argument("RobotKinematicsMjcf: the options have no robot");
  std::string xml = SceneHead(CompileSizes(Domain{}, options), options) + RobotMjcf(options) + "  </worldbody>\n";
  return xml + RobotActuatorsMjcf(options) + "</mujoco>\n";
}

std::string DomainToMjcf(const Domain& domain, const ObjectLibrary& objects, const SceneOptions& options) {
  const SceneLayout layout = LayoutScene(domain, options.layout);
  const SceneSizes sizes = options.sizes ? *options.sizes : PhysicsSizes(domain, options);
  std::string xml = SceneHead(sizes, options);
  for (size_t c = 0; c < domain.containers.size(); ++c) {
    xml += CupboardMjcf(static_cast<int>(c), domain.containers[c].interior, layout.frames[c],
                        layout.base_heights[c]);
  }
  xml += SideTableMjcf();
  for (size_t i = 0; i < domain.objects.size(); ++i) {
    const DomainObject& object = domain.objects[i];
    xml += ObjectMjcf(i, object, objects.asset(object.type), layout.frames[static_cast<size_t>(object.container)]);
  }
  if (!options.robot_mjcf.empty()) xml += RobotMjcf(options);
  xml += "  </worldbody>\n";
  if (!options.robot_mjcf.empty()) xml += RobotActuatorsMjcf(options);
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace rummage
