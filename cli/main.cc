// rummage: the command-line front end. Every subcommand prints results (or JSON with --json) and exits 2 with a
// one-line error naming the file and field on bad input.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Rummage: manipulation-based search for occluded objects (Wong, Kaelbling, Lozano-Perez 2013)"};
  app.set_version_flag("--version", "rummage 0.1.0");
  rummage::cli::RegisterPriorCommand(app);
  rummage::cli::RegisterPosteriorCommand(app);
  rummage::cli::RegisterQueryCommand(app);
  rummage::cli::RegisterDemoCommand(app);
  rummage::cli::RegisterBenchCommand(app);
  rummage::cli::RegisterPoliciesCommand(app);
  rummage::cli::RegisterUrdfCommand(app);
  rummage::cli::RegisterSceneCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rummage: error: " << e.what() << "\n";
    return 2;
  } catch (const rummage::InputError& e) {
    std::cerr << "rummage: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rummage: internal error: " << e.what() << "\n";
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << "rummage: error: a subcommand is required (prior, posterior, query, demo, bench, policies, urdf2mjcf); see rummage --help\n";
    return 2;
  }
  return 0;
}
