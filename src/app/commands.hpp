#pragma once
// Subcommand registration: each cmd_*.cpp adds one subcommand to the ttlsim CLI.
#include <CLI/CLI.hpp>

namespace ttlsim::app {

void register_version(CLI::App& app);
void register_psd(CLI::App& app);
void register_slurm(CLI::App& app);
void register_tdi(CLI::App& app);
void register_instrument(CLI::App& app);
void register_campaign(CLI::App& app);
void register_validate(CLI::App& app);
void register_simulate(CLI::App& app);
void register_run(CLI::App& app);
void register_orbits(CLI::App& app);

}  // namespace ttlsim::app
