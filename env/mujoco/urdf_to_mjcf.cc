#include "env/mujoco/urdf_to_mjcf.h"

#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <map>
#include <cmath>

#include "core/error.h"
#include "core/json_io.h"
#include "env/motion/urdf_model.h"

namespace rummage {
namespace {

constexpr double kArmature = 0.1;  // kg m^2 (or kg for slides) added to every joint
constexpr double kDamping = 20.0;

std::string Vec(const urdf::Vector3& v) { return fmt::format("{} {} {}", v.x, v.y, v.z); }
// MuJoCo quaternions are w x y z.
std::string Quat(const urdf::Rotation& r) { return fmt::format("{} {} {} {}", r.w, r.x, r.y, r.z); }

struct Extras {
  double base_x[2] = {-10, 10}, base_y[2] = {-10, 10};
  bool base_yaw = true, base_joints = true;
  std::string camera_name, camera_link;
  double horizontal_fov = 57.0;
  int width = 640, height = 480;
  double gain = 2000.0;
};

Extras ReadExtras(const std::string& path) {
  const nlohmann::json json = ReadJsonFile(path);
  const JsonField root(json, path);
  root.ExpectOnlyKeys({"description", "base_joints", "camera", "actuator_gain", "actuated_joints"});
  // Every URDF joint but the fixed ones gets a position actuator; the side file says so, and nothing else is offered.
  if (root.Has("actuated_joints") && root["actuated_joints"].AsString() != "all") {
    root["actuated_joints"].Fail("only \"all\" is supported");
  }
  Extras extras;
  if (root.Has("base_joints")) {
    const JsonField base = root["base_joints"];
    base.ExpectOnlyKeys({"x", "y", "yaw"});
    const std::vector<double> x = base["x"].AsFiniteDoubles(2), y = base["y"].AsFiniteDoubles(2);
    extras.base_x[0] = x[0];
    extras.base_x[1] = x[1];
    extras.base_y[0] = y[0];
    extras.base_y[1] = y[1];
    if (!(x[0] < x[1]) || !(y[0] < y[1])) base.Fail("expected [lower, upper] ranges with lower < upper");
    extras.base_yaw = base.Has("yaw") ? base["yaw"].AsBool() : true;
  } else {
    extras.base_joints = false;
  }
  if (root.Has("camera")) {
    const JsonField camera = root["camera"];
    camera.ExpectOnlyKeys({"name", "link", "horizontal_fov_deg", "width", "height"});
    extras.camera_name = camera["name"].AsString();
    extras.camera_link = camera["link"].AsString();
    extras.horizontal_fov = camera["horizontal_fov_deg"].AsPositiveDouble();
    if (extras.horizontal_fov >= 180.0) camera["horizontal_fov_deg"].Fail("expected less than 180 degrees");
    extras.width = camera["width"].AsNonNegativeInt32();
    extras.height = camera["height"].AsNonNegativeInt32();
    if (extras.width < 16 || extras.height < 16 || extras.width > 4096 || extras.height > 4096) {
      camera.Fail("expected a resolution from 16x16 to 4096x4096");
    }
  }
  if (root.Has("actuator_gain")) {
    extras.gain = root["actuator_gain"].AsPositiveDouble();
    if (extras.gain > 1e7) root["actuator_gain"].Fail("expected at most 1e7");
  }
  return extras;
}

class Writer {
 public:
  Writer(const urdf::ModelInterface& model, const Extras& extras, const std::string& source)
      : model_(model), extras_(extras), source_(source) {}

  std::string Write() {
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    if (!root) throw InputError(source_, "robot", "no root link");
    if (!extras_.camera_link.empty() && !model_.getLink(extras_.camera_link)) {
      throw InputError(source_, "camera.link", "no link '" + extras_.camera_link + "' in the URDF");
    }
    // The root link is a body of its own; with base joints it is the mobile base.
    std::string base_joints;
    if (extras_.base_joints) {
      base_joints = fmt::format(
          "      <joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\" range=\"{} {}\" damping=\"{}\"/>\n"
          "      <joint name=\"base_y\" type=\"slide\" axis=\"0 1 0\" range=\"{} {}\" damping=\"{}\"/>\n",
          extras_.base_x[0], extras_.base_x[1], 10 * kDamping, extras_.base_y[0], extras_.base_y[1], 10 * kDamping);
      actuators_ += fmt::format("    <position name=\"base_x\" joint=\"base_x\" kp=\"{0}\" ctrlrange=\"{1} {2}\"/>\n"
                                "    <position name=\"base_y\" joint=\"base_y\" kp=\"{0}\" ctrlrange=\"{3} {4}\"/>\n",
                                extras_.gain, extras_.base_x[0], extras_.base_x[1], extras_.base_y[0], extras_.base_y[1]);
      if (extras_.base_yaw) {
        base_joints += fmt::format("      <joint name=\"base_yaw\" type=\"hinge\" axis=\"0 0 1\" damping=\"{}\"/>\n", 10 * kDamping);
        actuators_ += fmt::format("    <position name=\"base_yaw\" joint=\"base_yaw\" kp=\"{}\"/>\n", extras_.gain);
      }
    }
    std::string body;
    Body(root, fmt::format("    <body name=\"{}\" pos=\"0 0 0\">\n", root->name) + base_joints, 2, &body);
    body += "    </body>\n";
    std::string xml = fmt::format("<mujoco model=\"{}\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n",
                                  model_.getName());
    xml += fmt::format("  <visual><global offwidth=\"{}\" offheight=\"{}\"/></visual>\n", extras_.width, extras_.height);
    xml += "  <worldbody>\n" + body + "  </worldbody>\n";
    if (!actuators_.empty()) xml += "  <actuator>\n" + actuators_ + "  </actuator>\n";
    xml += "</mujoco>\n";
    return xml;
  }

 private:
  void Body(const urdf::LinkConstSharedPtr& link, const std::string& joint_xml, int indent, std::string* out) {
    const std::string pad(static_cast<size_t>(indent), ' ');
    *out += joint_xml;
    if (link->inertial) {
      const auto& i = *link->inertial;
      *out += fmt::format("{}  <inertial pos=\"{}\" quat=\"{}\" mass=\"{}\" diaginertia=\"{} {} {}\"/>\n", pad,
                          Vec(i.origin.position), Quat(i.origin.rotation), std::max(i.mass, 1e-6),
                          std::max(i.ixx, 1e-9), std::max(i.iyy, 1e-9), std::max(i.izz, 1e-9));
    }
    for (const auto& collision : link->collision_array) Geom(*collision, link->name, pad + "  ", out);
    if (link->name == extras_.camera_link) {
      // URDF camera frames look along +x with +z up; MuJoCo cameras look along -z with +y up.
      const double aspect = static_cast<double>(extras_.height) / extras_.width;
      const double fovy = 2.0 * std::atan(std::tan(extras_.horizontal_fov * M_PI / 360.0) * aspect) * 180.0 / M_PI;
      *out += fmt::format("{}  <camera name=\"{}\" pos=\"0 0 0\" xyaxes=\"0 -1 0 0 0 1\" fovy=\"{}\"/>\n", pad,
                          extras_.camera_name, fovy);
    }
    for (const auto& child_joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(child_joint->child_link_name);
      const auto& origin = child_joint->parent_to_joint_origin_transform;
      std::string child_xml = fmt::format("{}  <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", pad, child->name,
                                          Vec(origin.position), Quat(origin.rotation));
      std::string joint = JointXml(*child_joint, pad + "    ");
      std::string inner;
      Body(child, child_xml + joint, indent + 2, &inner);
      *out += inner + pad + "  </body>\n";
    }
    (void)indent;
  }

  std::string JointXml(const urdf::Joint& joint, const std::string& pad) {
    const std::string axis = Vec(joint.axis);
    std::string range;
    if (joint.limits && joint.type != urdf::Joint::CONTINUOUS) {
      range = fmt::format(" range=\"{} {}\"", joint.limits->lower, joint.limits->upper);
    }
    std::string type;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        type = "hinge";
        break;
      case urdf::Joint::PRISMATIC:
        type = "slide";
        break;
      case urdf::Joint::FIXED:
        return "";
      default:
        throw InputError(source_, "joint " + joint.name, "unsupported joint type (revolute, continuous, prismatic, fixed)");
    }
    actuators_ += fmt::format("    <position name=\"{0}\" joint=\"{0}\" kp=\"{1}\"{2}/>\n", joint.name, extras_.gain,
                              range.empty() ? "" : " ctrl" + range.substr(1));
    // Armature and damping keep stiff position servos on light links stable at MuJoCo's explicit time step.
    return fmt::format("{}<joint name=\"{}\" type=\"{}\" axis=\"{}\"{} armature=\"{}\" damping=\"{}\"/>\n", pad,
                       joint.name, type, axis, range, kArmature, kDamping);
  }

  void Geom(const urdf::Collision& c, const std::string& link, const std::string& pad, std::string* out) {
    const std::string placement = fmt::format("pos=\"{}\" quat=\"{}\"", Vec(c.origin.position), Quat(c.origin.rotation));
    const urdf::GeometrySharedPtr& g = c.geometry;
    if (!g) return;
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& box = dynamic_cast<const urdf::Box&>(*g);
        *out += fmt::format("{}<geom type=\"box\" size=\"{} {} {}\" {}/>\n", pad, box.dim.x / 2, box.dim.y / 2,
                            box.dim.z / 2, placement);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(*g);
        *out += fmt::format("{}<geom type=\"cylinder\" size=\"{} {}\" {}/>\n", pad, cylinder.radius,
                            cylinder.length / 2, placement);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = dynamic_cast<const urdf::Sphere&>(*g);
        *out += fmt::format("{}<geom type=\"sphere\" size=\"{}\" {}/>\n", pad, sphere.radius, placement);
        break;
      }
      default:
        throw InputError(source_, "link " + link + " collision", "only box, cylinder and sphere geometry is supported");
    }
  }

  const urdf::ModelInterface& model_;
  const Extras& extras_;
  std::string source_;
  std::string actuators_;
};

}  // namespace

std::string UrdfToMjcf(const std::string& urdf_path, const std::string& extras_path) {
  const urdf::ModelInterfaceSharedPtr model = LoadCheckedUrdf(urdf_path);
  const Extras extras = ReadExtras(extras_path);
  return Writer(*model, extras, urdf_path).Write();
}

}  // namespace rummage
