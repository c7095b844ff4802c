// rummage scene --catalog C (--domain D.json | --generate INDEX [--seed S --target T]) [--robot-urdf U --robot-extras E]
//               [-o scene.xml] [--json]
// Writes the MuJoCo scene (MJCF) the MuJoCo world builds for a domain, to inspect or to open in MuJoCo's viewer.
#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/scene_mjcf.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage::cli {

void RegisterSceneCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scene", "Write the MuJoCo scene (MJCF) of a domain: cupboards, objects, side table");
  struct Args {
    std::string catalog, domain, target = "cup", robot_urdf, robot_extras, output = "-";
    int64_t generate = -1;
    uint64_t seed = 2013;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--catalog", args->catalog, "Object catalog with an MJCF asset per type")->required();
  auto* domain = cmd->add_option("--domain", args->domain, "Domain file (docs/formats.md)");
  cmd->add_option("--generate", args->generate, "Instead: generate kitchen domain number INDEX")->excludes(domain);
  cmd->add_option("--seed", args->seed, "Seed of the generated domain")->capture_default_str();
  cmd->add_option("--target", args->target, "Target type of the generated domain")->capture_default_str();
  auto* urdf = cmd->add_option("--robot-urdf", args->robot_urdf, "Add this robot (e.g. models/robots/pr2/pr2.urdf)");
  auto* extras = cmd->add_option("--robot-extras", args->robot_extras, "The robot's side file");
  urdf->needs(extras);
  extras->needs(urdf);
  cmd->add_option("-o,--output", args->output, "MJCF file to write ('-' prints it)");
  cmd->add_flag("--json", args->json, "Print a JSON summary (bodies, geoms, cameras, objects)");
  cmd->callback([args] {
    if (args->domain.empty() && args->generate < 0) throw InputError("--domain", "", "give --domain FILE or --generate INDEX");
    const Catalog catalog = Catalog::Load(args->catalog);
    const ObjectLibrary objects = ObjectLibrary::Load(catalog, args->catalog);
    Domain domain;
    if (!args->domain.empty()) {
      domain = Domain::FromJson(ReadJsonFile(args->domain), catalog, args->domain);
    } else {
      const KitchenDomainGenerator generator(catalog, KitchenDomainOptions{}, args->catalog);
      domain = generator.Generate(args->seed, static_cast<uint64_t>(args->generate),
                                  static_cast<int>(catalog.IndexOf(args->target, "--target", "")));
    }
    SceneOptions options;
    if (!args->robot_urdf.empty()) options.robot_mjcf = UrdfToMjcf(args->robot_urdf, args->robot_extras);
    const std::string mjcf = DomainToMjcf(domain, objects, options);
    const MjModelPtr model = LoadMjcfString(mjcf, "the scene");  // it must compile
    if (args->output == "-" && !args->json) {
      std::cout << mjcf;
    } else if (args->output != "-") {
      WriteFileAtomically(args->output, mjcf);
    }
    if (args->json) {
      WriteJson({{"output", args->output}, {"bodies", model->nbody}, {"geoms", model->ngeom},
                 {"cameras", model->ncam}, {"containers", domain.containers.size()},
                 {"objects", domain.objects.size()}},
                "-");
    }
  });
}

}  // namespace rummage::cli
