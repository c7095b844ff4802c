// rummage: the command-line front end. Every subcommand prints results (or JSON with --json) and exits 2 with a
// one-line error naming the file and field on bad input. Anything else that goes wrong is a bug in Rummage: it exits
// with kInternalErrorExit and says so. A command whose result is a fault (a trial that ended outside the search)
// exits kFaultExit (cli/command_common.h) with the reason.
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/version.h"

namespace {
constexpr int kBadInputExit = 2;
constexpr int kInternalErrorExit = 70;  // EX_SOFTWARE of sysexits.h
// Blocks from 1 MiB up are mapped and unmapped on their own. glibc's default threshold rises to the size of the
// largest mapped block freed (up to 32 MiB), after which a MuJoCo world's arena (tens of MiB, one per worker per
// domain) comes from the per-thread heaps and, once freed, stays there: over 180 trials of a pr2-arm suite on 2
// threads that kept 155 MiB more than was in use, against 5 MiB with the threshold fixed (scripts/arm_soak.sh rss).
constexpr int kMmapThresholdBytes = 1 << 20;
}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);  // fixed, so freed worlds go back to the system
  CLI::App app{"Rummage: manipulation-based search for occluded objects (Wong, Kaelbling, Lozano-Perez 2013)"};
  app.set_version_flag("--version", std::string("rummage ") + RUMMAGE_VERSION);
  rummage::cli::RegisterPriorCommand(app);
  rummage::cli::RegisterPosteriorCommand(app);
  rummage::cli::RegisterQueryCommand(app);
  rummage::cli::RegisterDemoCommand(app);
  rummage::cli::RegisterBenchCommand(app);
  rummage::cli::RegisterPoliciesCommand(app);
  rummage::cli::RegisterUrdfCommand(app);
  rummage::cli::RegisterSceneCommand(app);
  rummage::cli::RegisterEpisodeCommand(app);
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
    return kBadInputExit;
  } catch (const rummage::InputError& e) {
    std::cerr << "rummage: error: " << e.what() << "\n";
    return kBadInputExit;
  } catch (const rummage::cli::CommandFault& e) {
    std::cerr << "rummage: " << e.what() << "\n";
    return rummage::cli::kFaultExit;
  } catch (const std::exception& e) {
    std::cerr << "rummage: internal error (a bug in rummage; please report it with the command that caused it): "
              << e.what() << "\n";
    return kInternalErrorExit;
  } catch (...) {
    std::cerr << "rummage: internal error (a bug in rummage; please report it with the command that caused it): "
                 "an exception that is not a std::exception\n";
    return kInternalErrorExit;
  }
  if (app.get_subcommands().empty()) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    std::cerr << "rummage: error: a subcommand is required (" << names << "); see rummage --help\n";
    return kBadInputExit;
  }
  return 0;
}
