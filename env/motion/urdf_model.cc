#include "env/motion/urdf_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "core/error.h"
#include "core/json_io.h"

namespace rummage {
namespace {

// urdfdom reports what it dislikes through console_bridge (printed, and then it goes on without the bad element):
// keep the first warning or error to refuse the file with urdfdom's own reason.
class CapturedConsole final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && first.empty()) first = text;
  }
  std::string first;
};

std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// urdfdom links a joint's child into its parent's child list before it checks that the joints form a tree, so a
// joint whose child is its parent, or a loop of joints, leaves a cycle of shared_ptrs that is never freed (found by
// tests/fuzz/urdf_fuzzer.cc). Check the joint graph first, with the XML parser urdfdom itself uses; everything else
// about the file is left to urdfdom.
void CheckJointTree(const std::string& padded_text, const std::string& path) {
  TiXmlDocument document;
  document.Parse(padded_text.c_str());
  const TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
  if (!robot) return;  // urdfdom refuses it with its own reason
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::string> joint_of;   // child link -> the field naming the joint that names it
  size_t joints = 0;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    // A tree of at most kMaxUrdfLinks links has fewer joints; more would only make this walk long.
    if (++joints > kMaxUrdfLinks) throw InputError(path, "robot", "more than " + std::to_string(kMaxUrdfLinks) + " joints");
    const char* name = joint->Attribute("name");
    const std::string field = name && *name ? "joint " + std::string(name) : "joint #" + std::to_string(joints);
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link || !child_link) continue;  // urdfdom refuses it
    if (std::string(parent_link) == child_link) {
      throw InputError(path, field, std::string("its child link '") + child_link + "' is also its parent");
    }
    if (const auto [at, inserted] = parent_of.emplace(child_link, parent_link); !inserted) {
      throw InputError(path, field,
                       std::string("link '") + child_link + "' is already the child of " + joint_of[child_link] +
                           " (a URDF's joints form a tree)");
    }
    joint_of[child_link] = field;
  }
  // Each link has at most one parent now, so a loop shows as a walk up the parents that comes back to a link of
  // the same walk. Links already known to lead to a root end a walk early, so each link is walked once.
  std::map<std::string, int> walk_of;  // link -> the walk that reached it
  int walk = 0;
  for (const auto& [start, unused] : parent_of) {
    ++walk;
    for (std::string link = start; parent_of.count(link); link = parent_of[link]) {
      const auto [at, first_visit] = walk_of.emplace(link, walk);
      if (first_visit) continue;
      if (at->second == walk) {
        throw InputError(path, joint_of[link], "the joints form a loop through link '" + link + "'");
      }
      break;  // reached by an earlier walk, which found no loop from here
    }
  }
}

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& text, const std::string& path) {
  // Counted before urdfdom sees it: urdfdom recurses per link and long chains exhaust its stack.
  size_t links = 0;
  for (size_t at = text.find("<link"); at != std::string::npos; at = text.find("<link", at + 5)) ++links;
  if (links > kMaxUrdfLinks) {
    throw InputError(path, "robot", "more than " + std::to_string(kMaxUrdfLinks) + " links (" + std::to_string(links) + ")");
  }
  // TinyXML 2.6 (urdfdom's parser) reads past the end of truncated input; NULs after the text keep its reads
  // inside the buffer (found by tests/fuzz/urdf_fuzzer.cc).
  const std::string padded = text + std::string(256, '\0');
  CheckJointTree(padded, path);
  static std::mutex mutex;  // console_bridge's output handler is process-wide
  const std::lock_guard<std::mutex> lock(mutex);
  CapturedConsole console;
  console_bridge::useOutputHandler(&console);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(padded);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  if (!console.first.empty()) throw InputError(path, "robot", "urdfdom: " + OneLine(console.first));
  if (!model) throw InputError(path, "robot", "urdfdom cannot parse it (malformed URDF)");
  return model;
}

bool Finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
         std::isfinite(p.rotation.w);
}

// Non-finite numbers that urdfdom let through: refuse them rather than write a model MuJoCo would mangle.
void CheckFinite(const urdf::ModelInterface& model, const std::string& path) {
  for (const auto& [name, link] : model.links_) {
    if (link->inertial) {
      const urdf::Inertial& i = *link->inertial;
      if (!Finite(i.origin) || !std::isfinite(i.mass) || !(i.mass >= 0.0) || !std::isfinite(i.ixx) ||
          !std::isfinite(i.iyy) || !std::isfinite(i.izz) || !std::isfinite(i.ixy) || !std::isfinite(i.ixz) ||
          !std::isfinite(i.iyz)) {
        throw InputError(path, "link " + name + " inertial", "expected finite, non-negative values");
      }
    }
    for (const auto& collision : link->collision_array) {
      if (!Finite(collision->origin)) throw InputError(path, "link " + name + " collision origin", "expected finite values");
    }
  }
  for (const auto& [name, joint] : model.joints_) {
    if (!Finite(joint->parent_to_joint_origin_transform) || !std::isfinite(joint->axis.x) ||
        !std::isfinite(joint->axis.y) || !std::isfinite(joint->axis.z)) {
      throw InputError(path, "joint " + name, "expected a finite origin and axis");
    }
    if (joint->limits && (!std::isfinite(joint->limits->lower) || !std::isfinite(joint->limits->upper))) {
      throw InputError(path, "joint " + name + " limit", "expected finite limits");
    }
  }
}


}  // namespace

urdf::ModelInterfaceSharedPtr ParseCheckedUrdf(const std::string& text, const std::string& path) {
  urdf::ModelInterfaceSharedPtr model = ParseUrdf(text, path);
  CheckFinite(*model, path);
  return model;
}

urdf::ModelInterfaceSharedPtr LoadCheckedUrdf(const std::string& path) { return ParseCheckedUrdf(ReadTextFile(path), path); }

}  // namespace rummage
