// ttlsim command line (CLI11). Logs go to stderr through spdlog; results to files or stdout.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ttlsim: closed-loop LISA tilt-to-length Monte Carlo simulations"};
  app.require_subcommand(0, 1);
  int verbosity = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbosity, "More log output (repeat for debug)");
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  ttlsim::app::register_version(app);
  ttlsim::app::register_campaign(app);
  ttlsim::app::register_validate(app);
  ttlsim::app::register_simulate(app);
  ttlsim::app::register_run(app);
  ttlsim::app::register_orbits(app);
  ttlsim::app::register_psd(app);
  ttlsim::app::register_slurm(app);
  ttlsim::app::register_tdi(app);
  ttlsim::app::register_instrument(app);

  // A usage error is one line, like every other bad input.
  app.failure_message(
      [](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + " (see --help)\n"; });
  auto logger = spdlog::stderr_color_mt("ttlsim");
  spdlog::set_default_logger(logger);
  app.parse_complete_callback([&] {
    spdlog::set_level(quiet            ? spdlog::level::warn
                      : verbosity >= 2 ? spdlog::level::trace
                      : verbosity == 1 ? spdlog::level::debug
                                       : spdlog::level::info);
  });
  try {
    ttlsim::app::check_command_words(app, argc, argv);
    app.parse(argc, argv);
    if (argc == 1) std::cout << app.help();
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input (exit 2) like every other; --help and --version exit 0.
    return app.exit(e) == 0 ? 0 : static_cast<int>(ttlsim::ExitCode::bad_input);
  } catch (const ttlsim::Error& e) {
    spdlog::error("{}", e.what());
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return static_cast<int>(ttlsim::ExitCode::failure);
  }
  return 0;
}
