// Registration of the rummage subcommands (one file each).
#pragma once

#include <CLI/CLI.hpp>

namespace rummage::cli {

void RegisterPriorCommand(CLI::App& app);      // rummage prior fit
void RegisterPosteriorCommand(CLI::App& app);  // rummage posterior
void RegisterQueryCommand(CLI::App& app);      // rummage query
void RegisterDemoCommand(CLI::App& app);       // rummage demo cups-cans
void RegisterBenchCommand(CLI::App& app);      // rummage bench run / report / merge / slurm / status
void RegisterBenchAuditCommand(CLI::App& bench);  // rummage bench audit (called by RegisterBenchCommand)
void RegisterPoliciesCommand(CLI::App& app);   // rummage policies
void RegisterUrdfCommand(CLI::App& app);       // rummage urdf2mjcf
void RegisterSceneCommand(CLI::App& app);      // rummage scene / render
void RegisterEpisodeCommand(CLI::App& app);    // rummage episode

}  // namespace rummage::cli
