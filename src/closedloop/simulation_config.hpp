#pragma once
// The configuration of one closed-loop simulation (`ttlsim simulate --config FILE [--set k=v]...`):
//
//   duration = 86400.0          # simulated time [s], (0, 10 years]
//   params = "params/lisa.toml" # parameter file (plant, App. A noises, [dfacs]); default: the
//                               # project's default_parameter_path(); relative to the config file
//   dws_noise = 0.2e-9          # optional: DWS readout ASD [rad/√Hz] for both η and φ, ≥ 0
//   noise = true                # optional: false switches every sensing and actuation noise off
//   orbit_step = 600.0          # optional: node spacing of the orbital quantities [s], (0, 1e5]
//   spectra_navg = 5            # optional: Welch N_avg of the written ASDs (Nuttall4), ≥ 1
//   [orbits]                    # the orbits factory's table (orbits/orbits_factory.hpp);
//   kind = "keplerian"          # default: Keplerian orbits with default parameters
//
// Overrides are dotted keys with TOML literal values ("dws_noise=0", "orbits.kind=\"static\"").
// Unknown keys, wrong types and out-of-range values are InputErrors naming the file and the key.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orbits/orbits_factory.hpp"

namespace ttlsim::closedloop {

struct SimulationConfig {
  double duration = 86400.0;        // [s]
  std::filesystem::path params;     // empty: default_parameter_path()
  std::optional<double> dws_noise;  // [rad/√Hz]
  bool noise = true;
  double orbit_step = 600.0;  // [s]
  int spectra_navg = 5;
  orbits::OrbitsConfig orbits;
  std::string source;  // the file (for messages and provenance)
};

// Parses a configuration file with `--set` overrides applied before validation.
SimulationConfig load_simulation_config(const std::filesystem::path& file,
                                        const std::vector<std::string>& overrides = {});
// Same from text; relative paths resolve against base_dir; `source` names it in messages.
SimulationConfig parse_simulation_config(std::string_view text, const std::filesystem::path& base_dir,
                                         const std::string& source,
                                         const std::vector<std::string>& overrides = {});

}  // namespace ttlsim::closedloop
