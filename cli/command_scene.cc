// rummage scene  --catalog C (--domain D.json | --generate INDEX [--seed S --target T]) [--robot-urdf U
//                --robot-extras E] [-o scene.xml] [--json]
//   writes the MuJoCo scene (MJCF) the MuJoCo world builds for a domain, to inspect or open in MuJoCo's viewer.
// rummage render ... --container K [--width W --height H] -o view.png [--json]
//   renders what the robot sees when it looks into container K (colour, depth, segmentation side by side) and
//   prints the detections.
#include <algorithm>
#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/media/png_image.h"
#include "env/mujoco/frame_panels.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage::cli {
namespace {

// The flags both commands share: which domain, which catalog, which robot.
struct SceneArgs {
  std::string catalog, domain, target = "cup", robot_urdf, robot_extras, output = "-";
  int64_t generate = -1;
  uint64_t seed = 2013;
  int shelves_per_unit = 1;
  std::string layout = "row";
  bool json = false;

  void AddTo(CLI::App* cmd) {
    cmd->add_option("--catalog", catalog, "Object catalog with an MJCF asset per type")->required();
    auto* file = cmd->add_option("--domain", domain, "Domain file (docs/formats.md)");
    cmd->add_option("--generate", generate, "Instead: generate kitchen domain number INDEX")->excludes(file);
    cmd->add_option("--seed", seed, "Seed of the generated domain")->capture_default_str()->excludes(file);
    cmd->add_option("--target", target, "Target type of the generated domain")->capture_default_str()->excludes(file);
    auto* urdf = cmd->add_option("--robot-urdf", robot_urdf, "Add this robot (e.g. models/robots/pr2/pr2.urdf)");
    auto* extras = cmd->add_option("--robot-extras", robot_extras, "The robot's side file");
    urdf->needs(extras);
    extras->needs(urdf);
    cmd->add_option("--shelves-per-unit", shelves_per_unit, "1: a cupboard per container; 2-3: stacked shelf units")
        ->capture_default_str();
    cmd->add_option("--layout", layout, "row: cupboards side by side; ring: up to four around the robot (N, S, E, W)")
        ->capture_default_str();
  }

  // The MuJoCo world's options these flags set, checked by the options' own field list (the one place their bounds
  // are written), with errors naming the flag.
  MujocoWorldOptions WorldOptions(int width = 640, int height = 480) const {
    MujocoWorldOptions options;
    options.width = width;
    options.height = height;
    options.robot_urdf = robot_urdf;
    options.robot_extras = robot_extras;
    options.shelves_per_unit = shelves_per_unit;
    if (!ParseSceneArrangement(layout, &options.layout)) throw InputError("--layout", "", "must be row or ring (not '" + layout + "')");
    if (const std::optional<OptionProblem> problem = options.Problem()) {
      std::string flag = "--" + problem->key;
      std::replace(flag.begin(), flag.end(), '_', '-');
      throw InputError(flag, "", problem->message);
    }
    return options;
  }

  Domain LoadDomain(const Catalog& catalog_types) const {
    if (!domain.empty()) return Domain::FromJson(ReadJsonFile(domain), catalog_types, domain);
    if (generate < 0) throw InputError("--domain", "", "give --domain FILE or --generate INDEX");
    const KitchenDomainGenerator generator(catalog_types, KitchenDomainOptions{}, catalog);
    return generator.Generate(seed, static_cast<uint64_t>(generate),
                              static_cast<int>(catalog_types.IndexOf(target, "--target", "")));
  }
};

void RegisterScene(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scene", "Write the MuJoCo scene (MJCF) of a domain: cupboards, objects, side table");
  auto args = std::make_shared<SceneArgs>();
  args->AddTo(cmd);
  cmd->add_option("-o,--output", args->output, "MJCF file to write ('-' prints it)");
  cmd->add_flag("--json", args->json, "Print a JSON summary (bodies, geoms, cameras, objects) instead of the MJCF");
  cmd->callback([args] {
    const Catalog catalog = Catalog::Load(args->catalog);
    const ObjectLibrary objects = ObjectLibrary::Load(catalog, args->catalog);
    const Domain domain = args->LoadDomain(catalog);
    SceneOptions options;
    options.layout = args->WorldOptions().Layout();
    if (!args->robot_urdf.empty()) options.robot_mjcf = UrdfToMjcf(args->robot_urdf, args->robot_extras);
    const std::string mjcf = DomainToMjcf(domain, objects, options);
    const MjModelPtr model = LoadMjcfString(mjcf, "the scene");  // it must compile
    WriteOutput(mjcf, args->output, args->json);
    if (args->json) {
      WriteJson({{"output", args->output}, {"bodies", model->nbody}, {"geoms", model->ngeom},
                 {"cameras", model->ncam}, {"containers", domain.containers.size()},
                 {"objects", domain.objects.size()}},
                "-");
    }
  });
}

void RegisterRender(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render", "Render what the robot sees looking into a container (PNG), headlessly");
  struct Args : SceneArgs {
    int container = 0, width = 640, height = 480;
  };
  auto args = std::make_shared<Args>();
  args->AddTo(cmd);
  cmd->add_option("--container", args->container, "Container to look into")->capture_default_str();
  cmd->add_option("--width", args->width, "Camera width in pixels")->capture_default_str();
  cmd->add_option("--height", args->height, "Camera height in pixels")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "PNG file to write: colour | depth | segmentation")->required();
  cmd->add_flag("--json", args->json, "Print the detections as JSON");
  cmd->callback([args] {
    const Catalog catalog = Catalog::Load(args->catalog);
    const ObjectLibrary objects = ObjectLibrary::Load(catalog, args->catalog);
    const Domain domain = args->LoadDomain(catalog);
    if (args->container < 0 || args->container >= static_cast<int>(domain.containers.size())) {
      throw InputError("--container", "", "no container " + std::to_string(args->container) + " in the domain (it has " +
                                              std::to_string(domain.containers.size()) + ")");
    }
    const MujocoWorldOptions options = args->WorldOptions(args->width, args->height);
    const std::unique_ptr<EglContext> egl = EglContext::Create();
    MujocoWorld world(domain, catalog, objects, options);
    const StepResult look = world.Step(Action::Look(args->container));
    WriteFileAtomically(args->output, EncodePng(FramePanels(world.RenderPicture(), world.model())));
    if (args->json) {
      nlohmann::json detections = nlohmann::json::array();
      for (const ObjectSighting& s : look.observation.objects) {
        detections.push_back({{"object", s.object}, {"type", catalog.type(static_cast<size_t>(s.type)).name}});
      }
      WriteJson({{"output", args->output}, {"container", args->container}, {"detections", detections},
                 {"visible_objects", look.info.visible_objects},
                 {"objects_in_container", domain.ObjectsIn(args->container).size()}},
                "-");
    }
  });
}

}  // namespace

void RegisterSceneCommand(CLI::App& app) {
  RegisterScene(app);
  RegisterRender(app);
}

}  // namespace rummage::cli
