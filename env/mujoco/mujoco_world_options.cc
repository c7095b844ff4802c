#include "env/mujoco/mujoco_world_options.h"

#include <filesystem>

#include "core/data_paths.h"
#include "env/motion/joint_space_planner.h"

namespace rummage {

const char* RemovalStrategyName(RemovalStrategy strategy) { return NameIn(kRemovalStrategyNames, strategy); }

bool ParseRemovalStrategy(const std::string& name, RemovalStrategy* strategy) {
  return ParseIn(kRemovalStrategyNames, name, strategy);
}

const OptionList<MujocoWorldOptions>& MujocoWorldOptions::Fields() {
  using O = MujocoWorldOptions;
  // A robot file named relative to the suite file, which must exist.
  const auto path = [](const char* key, std::string O::*member, const char* meaning) {
    OptionList<O>::Field field;
    field.key = key;
    field.type = "path";
    field.meaning = meaning;
    field.read = [member](const JsonField& value, O& o) {
      o.*member = ResolveBesideOrShipped(value.AsString(), value.source());
      if (!std::filesystem::exists(o.*member)) {
        value.Fail("no such file " + o.*member + " (looked beside the suite and among the shipped suites)");
      }
    };
    field.show = [](const O&) { return std::string("none"); };
    field.outside = "no/such/robot.file";
    return field;
  };
  OptionList<O>::Field planner;
  planner.key = "arm_planner";
  planner.type = "string";
  planner.bounds = "an OMPL geometric planner's name, lower case (`JointSpacePlanner::PlannerNames`)";
  planner.meaning = "pr2-arm: the planner of every arm path";
  planner.read = [](const JsonField& value, O& o) { o.arm.planner.planner = value.AsString(); };
  planner.check = [](const O& o) { return UnknownPlannerProblem(o.arm.planner.planner); };
  planner.show = [](const O& o) { return "\"" + o.arm.planner.planner + "\""; };
  planner.outside = "no-such-planner";
  static const std::string kParamsKey = "arm_planner_params";
  OptionList<O>::Field params;
  params.key = kParamsKey;
  params.type = "object";
  params.bounds = "the planner's own parameters";
  params.meaning = "pr2-arm: OMPL parameter name -> value, checked against the planner's declared parameters";
  params.read = [](const JsonField& value, O& o) {
    if (!value.value().is_object()) value.Fail("must be an object of OMPL parameter names and values");
    for (const auto& [name, v] : value.value().items()) {
      // OMPL takes every parameter as text; numbers and booleans are written as JSON spells them.
      o.arm.planner.params[name] = v.is_string() ? v.get<std::string>() : v.dump();
    }
  };
  params.show = [](const O&) { return std::string("{}"); };
  params.outside = nlohmann::json::array({1});
  static const OptionList<O> list =
      OptionList<O>()
          .Int("width", [](auto& o) -> auto& { return o.width; }, Bounds::Closed(16, 1920), "pixels",
               "camera image width (the PR2's Kinect: 640)")
          .Int("height", [](auto& o) -> auto& { return o.height; }, Bounds::Closed(16, 1440), "pixels",
               "camera image height (the PR2's Kinect: 480)")
          .Int("min_pixels", [](auto& o) -> auto& { return o.min_pixels; }, Bounds::Closed(1, 1000000), "",
               "visible pixels an object needs to be detected")
          .Int("cloud_stride", [](auto& o) -> auto& { return o.cloud_stride; }, Bounds::Closed(1, 64), "",
               "every n-th pixel becomes a point of the cloud that maps free space")
          .Number("settle_seconds", [](auto& o) -> auto& { return o.settle_seconds; }, Bounds::Closed(0, 10),
                  "seconds", "simulated after each removal")
          .Custom(path("robot_urdf", &O::robot_urdf, "the robot whose head camera looks; none: a fixed camera per cupboard"))
          .Custom(path("robot_extras", &O::robot_extras, "the robot's MJCF side file (rummage urdf2mjcf), with robot_urdf"))
          .Number("miss_rate", [](auto& o) -> auto& { return o.miss_rate; }, Bounds::ClosedOpen(0, 1), "",
                  "noisy detector: the chance that a visible object goes unreported")
          .Number("confusion_rate", [](auto& o) -> auto& { return o.confusion_rate; }, Bounds::Closed(0, 1), "",
                  "noisy detector: the chance that a detection reports another type")
          .Int("shelves_per_unit", [](auto& o) -> auto& { return o.shelves_per_unit; }, Bounds::Closed(1, 3), "",
               "1: a cupboard per container; 2-3: containers stacked into shelf units")
          .Int("max_contacts", [](auto& o) -> auto& { return o.max_contacts; }, Bounds::Closed(0, 1000000), "",
               "MuJoCo's contact buffer; 0: sized by the number of objects")
          .Number("floor_height", [](auto& o) -> auto& { return o.floor_height; }, Bounds::ZeroOr(0.3, 2), "metres",
                  "the interior floor of every cupboard (of a unit's bottom shelf); 0: 1.30 for cupboards, 0.70 for "
                  "shelf units")
          .Choice("layout", [](auto& o) -> auto& { return o.layout; }, kSceneArrangementNames,
                  "row: cupboards side by side; ring: up to four around the robot (N, S, E, W)")
          .Number("stand_off", [](auto& o) -> auto& { return o.stand_off; }, Bounds::Closed(0.5, 3), "metres",
                  "between the robot's base centre and a cupboard's opening")
          .Choice("removal", [](auto& o) -> auto& { return o.removal; }, kRemovalStrategyNames,
                  "scripted: objects slide out; pr2-arm: the PR2's arm takes them out")
          .Text("arm", [](auto& o) -> auto& { return o.arms; }, {"r", "l", "both"},
                "pr2-arm: the arms that remove; both: the right plans first, the left where the right has no plan")
          .Custom(std::move(planner))
          .Custom(std::move(params))
          .Int("arm_work_limit", [](auto& o) -> auto& { return o.arm.planner.work_limit; },
               Bounds::Closed(100, 10000000), "validity checks",
               "pr2-arm: planning work per arm path (the same on any machine)")
          .Number("arm_time_limit", [](auto& o) -> auto& { return o.arm.planner.time_limit; },
                  Bounds::OpenClosed(0, 60), "seconds",
                  "pr2-arm: a wall-clock guard per arm path, far above what arm_work_limit takes")
          .Rule([](const O& o) -> std::optional<OptionProblem> {
            if (o.robot_urdf.empty() == o.robot_extras.empty()) return std::nullopt;
            return OptionProblem{"robot_urdf", "robot_urdf and robot_extras go together"};
          })
          .Rule([](const O& o) -> std::optional<OptionProblem> {
            if (o.layout != SceneArrangement::kRing || o.shelves_per_unit == 1) return std::nullopt;
            return OptionProblem{"shelves_per_unit", "a ring layout has cupboards, not shelf units (shelves_per_unit 1)"};
          })
          .Rule([](const O& o) -> std::optional<OptionProblem> {
            // Each parameter by its own key, checked against what OMPL's planner declares.
            const std::optional<OptionProblem> param = PlannerParamsProblem(o.arm.planner);
            if (!param) return std::nullopt;
            return OptionProblem{kParamsKey + "." + param->key, param->message};
          })
          .Rule([](const O& o) -> std::optional<OptionProblem> {
            if (o.removal != RemovalStrategy::kPr2Arm || !o.robot_urdf.empty()) return std::nullopt;
            return OptionProblem{"removal", "pr2-arm removals need the robot (robot_urdf and robot_extras)"};
          });
  return list;
}

std::optional<OptionProblem> MujocoWorldOptions::Problem() const {
  if (std::optional<OptionProblem> problem = Fields().Problem(*this)) return problem;
  // Settings no suite sets (C++ callers only), named as the struct names them.
  if (!(max_range > 0.0)) return OptionProblem{"max_range", "max_range must be positive"};
  if (removal == RemovalStrategy::kPr2Arm) {
    if (std::optional<OptionProblem> problem = arm.Problem()) return OptionProblem{"arm." + problem->key, problem->message};
  }
  return std::nullopt;
}

std::vector<std::string> MujocoWorldOptions::ArmSides() const {
  if (arms == "both") return {"r", "l"};
  return {arms};
}

LayoutOptions MujocoWorldOptions::Layout() const {
  LayoutOptions layout_options;
  layout_options.arrangement = layout;
  layout_options.shelves_per_unit = shelves_per_unit;
  layout_options.floor_height = floor_height;
  layout_options.ring_radius = stand_off;  // so that every look is from the middle of the ring
  return layout_options;
}

}  // namespace rummage
