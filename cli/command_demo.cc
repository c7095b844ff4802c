// rummage demo cups-cans -o DIR: the paper's Fig. 2 demonstration, as CSV and PNG/SVG plots.
#include <filesystem>
#include <iostream>

#include "benchmark/demos/cups_cans.h"
#include "benchmark/plots/python_plot.h"
#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"

extern const char* const kCupsCansPlotScript;

namespace rummage::cli {

void RegisterDemoCommand(CLI::App& app) {
  CLI::App* demo = app.add_subcommand("demo", "Demonstrations of the model");
  demo->require_subcommand(1);
  CLI::App* cups = demo->add_subcommand("cups-cans", "Sec. III-C / Fig. 2: cups revealed one by one, P(can) and theta");
  struct Args {
    std::string output = "out/cups-cans";
    CupsCansOptions options;
    bool json = false, no_plot = false;
  };
  auto args = std::make_shared<Args>();
  cups->add_option("-o,--output", args->output, "Output directory (created if missing)")->capture_default_str();
  cups->add_option("--seed", args->options.seed, "Random seed")->capture_default_str();
  cups->add_option("--samples", args->options.samples, "Posterior samples per step")->capture_default_str();
  cups->add_flag("--no-plot", args->no_plot, "Write the CSV only");
  cups->add_flag("--json", args->json, "Print the rows as JSON");
  cups->callback([args] {
    if (args->options.samples < 1) throw InputError("--samples", "", "expected at least 1");
    std::error_code ec;
    std::filesystem::create_directories(args->output, ec);
    if (ec) throw InputError(args->output, "", "cannot create output directory: " + ec.message());
    const std::vector<CupsCansRow> rows = RunCupsCansDemo(args->options);
    const std::string csv_path = args->output + "/cups_cans.csv";
    WriteFileAtomically(csv_path, CupsCansCsv(rows));
    if (!args->no_plot) {
      RunPythonScript("cups_cans.py", kCupsCansPlotScript,
                      {csv_path, args->output + "/cups_cans.png", args->output + "/cups_cans.svg"});
    }
    if (args->json) {
      nlohmann::json out = nlohmann::json::array();
      for (const CupsCansRow& r : rows) {
        out.push_back({{"prior", r.prior}, {"training_containers", r.training_containers}, {"revealed_cups", r.revealed},
                       {"theta_cup", r.theta_cup}, {"theta_can", r.theta_can}, {"p_cup", r.p_cup},
                       {"p_can", r.p_can}, {"expected_hidden", r.expected_hidden}});
      }
      WriteJson({{"rows", out}, {"csv", csv_path}, {"seed", args->options.seed}}, "-");
    } else {
      std::cout << "wrote " << csv_path << (args->no_plot ? "" : " and cups_cans.png/.svg") << "\n";
    }
  });
}

}  // namespace rummage::cli
