#include "env/mujoco/scene_mjcf.h"

#include <fmt/format.h>

namespace rummage {

SceneLayout LayoutScene(const Domain& domain) {
  SceneLayout layout;
  double x = 0.0;
  for (const ContainerGeometry& c : domain.containers) {
    layout.container_origins.emplace_back(x, 0.0, kInteriorFloorHeight);
    x += c.interior[0] + 2 * kWallThickness + kCupboardGap;
  }
  return layout;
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

}  // namespace

std::string DomainToMjcf(const Domain& domain, const Catalog& catalog, int offscreen_width, int offscreen_height,
                         double density, const std::string& robot_mjcf) {
  const SceneLayout layout = LayoutScene(domain);
  std::string xml = fmt::format(
      "<mujoco model=\"rummage-domain\">\n"
      "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
      "  <option timestep=\"0.002\"/>\n"
      // MuJoCo 2.2 preallocates contacts; a cupboard row of some fifty objects needs far more than the defaults.
      "  <size njmax=\"{}\" nconmax=\"{}\"/>\n"
      "  <visual><global offwidth=\"{}\" offheight=\"{}\"/><map znear=\"0.01\" zfar=\"50\"/></visual>\n"
      "  <default><geom friction=\"0.8 0.01 0.001\" condim=\"4\" solref=\"0.005 1\"/></default>\n"
      "  <worldbody>\n"
      "    <light pos=\"0 -2 3\" dir=\"0 0.5 -1\" directional=\"true\"/>\n"
      "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" rgba=\"0.8 0.8 0.8 1\"/>\n",
      40 * (domain.objects.size() + 10), 10 * (domain.objects.size() + 10), offscreen_width, offscreen_height);
  for (size_t c = 0; c < domain.containers.size(); ++c) {
    const auto& in = domain.containers[c].interior;
    const Eigen::Vector3d& o = layout.container_origins[c];
    const double t = kWallThickness, hw = in[0] / 2, hd = in[1] / 2, hh = in[2] / 2;
    const double cx = o.x() + hw, cy = o.y() + hd, cz = o.z() + hh;
    xml += fmt::format("    <body name=\"cupboard_{}\">\n", c);
    // Plinth up to the interior floor, back wall, side walls and top: open at the front (-y).
    xml += fmt::format("      <geom name=\"cupboard_{}_plinth\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" rgba=\"0.55 0.4 0.25 1\"/>\n",
                       c, cx, cy + t / 2, o.z() / 2, hw + t, hd + t / 2, o.z() / 2);
    xml += fmt::format("      <geom name=\"cupboard_{}_back\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" rgba=\"0.6 0.45 0.3 1\"/>\n",
                       c, cx, o.y() + in[1] + t / 2, cz, hw + t, t / 2, hh);
    xml += fmt::format("      <geom name=\"cupboard_{}_left\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" rgba=\"0.6 0.45 0.3 1\"/>\n",
                       c, o.x() - t / 2, cy, cz, t / 2, hd, hh);
    xml += fmt::format("      <geom name=\"cupboard_{}_right\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" rgba=\"0.6 0.45 0.3 1\"/>\n",
                       c, o.x() + in[0] + t / 2, cy, cz, t / 2, hd, hh);
    xml += fmt::format("      <geom name=\"cupboard_{}_top\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" rgba=\"0.6 0.45 0.3 1\"/>\n",
                       c, cx, cy + t / 2, o.z() + in[2] + t / 2, hw + t, hd + t / 2, t / 2);
    xml += "    </body>\n";
    // A camera in front of the opening, looking straight in (+y): camera x = world x, camera y = world z.
    xml += fmt::format("    <camera name=\"look_{}\" pos=\"{} {} {}\" xyaxes=\"1 0 0 0 0 1\" fovy=\"45\"/>\n", c, cx,
                       o.y() - 0.8, cz);
  }
  for (size_t i = 0; i < domain.objects.size(); ++i) {
    const DomainObject& object = domain.objects[i];
    const ObjectType& type = catalog.type(static_cast<size_t>(object.type));
    const Eigen::Vector3d& o = layout.container_origins[static_cast<size_t>(object.container)];
    const Box3& b = object.box;
    const double px = o.x() + 0.5 * (b.min[0] + b.max[0]), py = o.y() + 0.5 * (b.min[1] + b.max[1]);
    const double half_height = 0.5 * (b.max[2] - b.min[2]);
    const double pz = o.z() + b.min[2] + half_height;
    const std::string rgba = fmt::format("{} {} {} 1", type.color[0], type.color[1], type.color[2]);
    // Geoms are kClearance narrower than their boxes, so neighbours standing side by side do not start in
    // contact (which would push them apart).
    std::string geom;
    if (type.shape == Shape::kCylinder) {
      geom = fmt::format("type=\"cylinder\" size=\"{} {}\"", 0.5 * (b.max[0] - b.min[0] - kClearance), half_height);
    } else {
      geom = fmt::format("type=\"box\" size=\"{} {} {}\"", 0.5 * (b.max[0] - b.min[0] - kClearance),
                         0.5 * (b.max[1] - b.min[1] - kClearance), half_height);
    }
    xml += fmt::format(
        "    <body name=\"object_{0}\" pos=\"{1} {2} {3}\">\n"
        "      <freejoint/>\n"
        "      <geom name=\"object_{0}\" {4} density=\"{5}\" rgba=\"{6}\"/>\n"
        "    </body>\n",
        i, px, py, pz, geom, density, rgba);
  }
  if (!robot_mjcf.empty()) xml += NonColliding(Section(robot_mjcf, "worldbody"));
  xml += "  </worldbody>\n";
  if (!robot_mjcf.empty()) xml += "  <actuator>" + Section(robot_mjcf, "actuator") + "  </actuator>\n";
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace rummage
