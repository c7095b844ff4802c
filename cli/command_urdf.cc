// rummage urdf2mjcf --urdf robot.urdf --extras robot_mjcf.json -o robot.xml
#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/urdf_to_mjcf.h"

namespace rummage::cli {

void RegisterUrdfCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("urdf2mjcf", "Convert a robot's URDF (urdfdom) to MJCF, with a side file of extras");
  struct Args {
    std::string urdf, extras, output = "-";
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--urdf", args->urdf, "Robot description, e.g. models/robots/pr2/pr2.urdf")->required();
  cmd->add_option("--extras", args->extras, "Side file: base joints, camera, actuator gain")->required();
  cmd->add_option("-o,--output", args->output, "MJCF file to write ('-' prints it)");
  cmd->add_flag("--json", args->json, "Print a JSON summary (bodies, joints, actuators, cameras)");
  cmd->callback([args] {
    const std::string mjcf = UrdfToMjcf(args->urdf, args->extras);
    const MjModelPtr model = LoadMjcfString(mjcf, args->urdf + " (converted)");  // it must compile
    WriteOutput(mjcf, args->output, args->json);
    if (args->json) {
      WriteJson({{"output", args->output}, {"bodies", model->nbody}, {"joints", model->njnt},
                 {"actuators", model->nu}, {"cameras", model->ncam}},
                "-");
    }
  });
}

}  // namespace rummage::cli
