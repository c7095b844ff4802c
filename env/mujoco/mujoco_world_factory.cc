#include "env/mujoco/mujoco_world_factory.h"

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "core/error.h"
#include "core/json_io.h"
#include "env/motion/arm_chain.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/object_library.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage {

namespace {

class MujocoWorldFactory final : public WorldFactory {
 public:
  MujocoWorldFactory(const Catalog& catalog, ObjectLibrary objects, const MujocoWorldOptions& options,
                     std::string dependency_text)
      : catalog_(catalog), objects_(std::move(objects)), options_(options), dependency_text_(std::move(dependency_text)) {}

  const std::string& name() const override { return name_; }
  std::unique_ptr<World> Create(const Domain& domain) const override {
    EnsureThreadEglContext();  // rendering needs an OpenGL context current on this thread
    return std::make_unique<MujocoWorld>(domain, catalog_, objects_, options_);
  }
  std::unique_ptr<World> CreateForViewing(const Domain& domain) const override {
    EnsureThreadEglContext();
    return std::make_unique<MujocoWorld>(domain, catalog_, objects_, options_, MujocoWorld::Use::kViewOnly);
  }
  std::string DependencyText() const override { return dependency_text_; }
  nlohmann::json Describe() const override {
    // "rendering": what renders here; every thread chooses alike.
    nlohmann::json described = {{"name", name_},
                                {"cost_model", CostModelName(options_.cost_model)},
                                {"width", options_.width},
                                {"height", options_.height},
                                {"robot", !options_.robot_urdf.empty()},
                                {"removal", RemovalStrategyName(options_.removal)},
                                {"layout", SceneArrangementName(options_.layout)},
                                {"mujoco", mj_versionString()},
                                {"rendering", ThreadRenderingInfo().ToJson()}};
    if (options_.removal == RemovalStrategy::kPr2Arm) described["arm"] = options_.arms;
    return described;
  }
  std::optional<RenderingInfo> Rendering() const override { return ThreadRenderingInfo(); }

 private:
  std::string name_ = "mujoco";
  Catalog catalog_;  // a copy: the factory may outlive the suite object it was configured from
  ObjectLibrary objects_;
  MujocoWorldOptions options_;
  std::string dependency_text_;
};

MujocoWorldOptions ParseOptions(const JsonField& block, const std::string& suite_path) {
  MujocoWorldOptions options;
  options.arm.source = suite_path;
  MujocoWorldOptions::Fields().Read(block, &options);
  if (options.removal == RemovalStrategy::kPr2Arm) {
    // The robot has the arms, checked now rather than in the first trial (the URDF's errors name the URDF); the
    // planner's settings were checked with the block's other keys.
    for (const std::string& side : options.ArmSides()) {
      ReadArmChain(options.robot_urdf, "torso_lift_link", side + "_gripper_tool_frame");
    }
  }
  return options;
}

}  // namespace

void RegisterMujocoWorld(WorldRegistry& registry) {
  registry.Register(
      {"mujoco", "Domains as MuJoCo scenes seen through rendered cameras (the PR2's head camera with a robot)",
       [](const WorldConfig& config) -> std::unique_ptr<WorldFactory> {
         static const nlohmann::json kEmpty = nlohmann::json::object();
         MujocoWorldOptions options =
             ParseOptions(JsonField(config.options ? *config.options : kEmpty, config.suite_path, "mujoco"),
                          config.suite_path);
         options.cost_model = config.cost_model;
         if (!options.robot_urdf.empty()) options.robot_mjcf = UrdfToMjcf(options.robot_urdf, options.robot_extras);
         ObjectLibrary objects = ObjectLibrary::Load(*config.catalog, config.catalog_path);
         // The results depend on the assets' and the robot's text too. Length-prefixed, so moving text from one
         // file to the next changes the hash.
         std::string texts;
         const auto add = [&](const std::string& text) { texts += std::to_string(text.size()) + ":" + text; };
         for (size_t i = 0; i < config.catalog->size(); ++i) add(objects.asset(static_cast<int>(i)).text);
         if (!options.robot_urdf.empty()) {
           add(ReadTextFile(options.robot_urdf));
           add(ReadTextFile(options.robot_extras));
         }
         return std::make_unique<MujocoWorldFactory>(*config.catalog, std::move(objects), options, std::move(texts));
       }});
}

}  // namespace rummage
