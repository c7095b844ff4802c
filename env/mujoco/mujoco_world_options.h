// The MuJoCo world's options: what a suite's "mujoco" block sets, each key named once (Fields()), and what only
// C++ callers set. The world (mujoco_world.h) and its factory (mujoco_world_factory.h) read them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/options.h"
#include "env/cost_model.h"
#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/scene_mjcf.h"

namespace rummage {

// How a removal is carried out. kScripted: the object slides out along ScriptedRemovalPath (fast suites). kPr2Arm:
// the PR2's arm takes it out (env/mujoco/arm_removal.cc): the robot's geoms collide, removals are planned with OMPL
// and executed with the physics running, and costs are the seconds the robot moves.
enum class RemovalStrategy { kScripted, kPr2Arm };
constexpr EnumName<RemovalStrategy> kRemovalStrategyNames[] = {{RemovalStrategy::kScripted, "scripted"},
                                                               {RemovalStrategy::kPr2Arm, "pr2-arm"}};
const char* RemovalStrategyName(RemovalStrategy strategy);  // "scripted", "pr2-arm"
bool ParseRemovalStrategy(const std::string& name, RemovalStrategy* strategy);

// The PR2's speeds where its URDF states none: the base drives at kBaseSpeed, turns at kBaseTurnSpeed, and backs
// out of a cupboard at kBaseRetreatSpeed holding what it took.
constexpr double kBaseSpeed = 0.5, kBaseRetreatSpeed = 0.25;  // m/s
constexpr double kBaseTurnSpeed = 1.0;                         // rad/s

struct MujocoWorldOptions {
  int width = 320, height = 240;  // camera resolution (the PR2's Kinect is 640 x 480)
  int min_pixels = 30;            // visible pixels for a detection
  int cloud_stride = 2;           // every n-th pixel becomes a point
  double max_range = 5.0;         // metres; farther returns mark free space only
  double settle_seconds = 0.2;    // simulated after each removal
  // The robot whose head camera looks (URDF + side file, see rummage urdf2mjcf); empty = a fixed camera in front
  // of each cupboard.
  std::string robot_urdf, robot_extras;
  std::string robot_camera = "head_camera";
  // The robot already converted (UrdfToMjcf of robot_urdf and robot_extras): the world factory converts it once
  // per suite instead of once per world. Empty: the world converts it.
  std::string robot_mjcf;
  double stand_off = 1.2;         // metres between the robot's base centre and the cupboard opening
  // kRow: cupboards side by side; kRing: up to four around the robot (N, S, E, W), their openings stand_off from
  // the origin, so the robot looks into each from there by turning (LayoutScene).
  SceneArrangement layout = SceneArrangement::kRow;
  int shelves_per_unit = 1;       // 1: a cupboard per container; 2-3: stacked into shelf units (LayoutScene)
  double floor_height = 0.0;      // metres, the interior floor of each cupboard (of a unit's lowest shelf); 0 = LayoutScene's
  double miss_rate = 0.0;         // noisy detector, see above; 0 and 0 = perfect recognition
  double confusion_rate = 0.0;
  int max_contacts = 0;           // MuJoCo's contact buffer; 0 = sized by the number of objects
  CostModel cost_model = CostModel::kUnit;  // kScripted only: pr2-arm removals cost the seconds they take
  RemovalStrategy removal = RemovalStrategy::kScripted;
  // kPr2Arm: the arms that remove (suite key arm): "r", "l", or "both": the right arm plans first and the left
  // where the right has no plan (e.g. objects near the right wall that the right arm finds no path to).
  std::string arms = "both";
  // kPr2Arm: each arm's planner (suite keys arm_planner, arm_planner_params, arm_work_limit, arm_time_limit) and the IK, collision
  // and timing settings of ArmOptions (its urdf is robot_urdf, its side each of ArmSides()).
  ArmOptions arm;
  std::vector<std::string> ArmSides() const;
  // A suite's "mujoco" block, each key named once: parsing, bounds, errors and docs/formats.md's table.
  static const OptionList<MujocoWorldOptions>& Fields();
  // The first bad option: by its suite key (Fields()), or for what no suite sets, by its member's name.
  std::optional<OptionProblem> Problem() const;
  LayoutOptions Layout() const;  // the scene's arrangement, as these options say
};

}  // namespace rummage
