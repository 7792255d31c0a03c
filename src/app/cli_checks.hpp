#pragma once
// Checks of command-line values shared by the subcommands; each failure is one line and exit 2.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace ttlsim::app {

// A 64-bit unsigned option (seeds): digits only, at most 2^64 − 1; "-1", "1.5" and "1e3" are refused
// (a plain std::uint64_t option reads "-1" as 2^64 − 1).
CLI::Option* add_unsigned_option(CLI::App* cmd, const std::string& name, std::uint64_t& value,
                                 const std::string& help);

// A file to read that exists and is not a directory (--config).
extern const CLI::Validator readable_file;

// InputError when path is a campaign's results file (its journal is beside it, or its schema
// attribute says so): option names the flag that would overwrite it.
void refuse_campaign_results(const std::string& path, const std::string& option);

// InputError when the first word after ttlsim (or after a command that has commands) is not one
// of them, naming the closest; CLI11 would otherwise skip it and parse the rest.
void check_command_words(const CLI::App& app, int argc, char** argv);

}  // namespace ttlsim::app
