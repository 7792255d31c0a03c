#pragma once
// Build orbits from a configuration (a scenario's [orbits] table): kind = "keplerian" | "static" |
// "lisa-orbits-file" | "oem". Bad input (unknown kind or key, missing file, missing dataset, wrong
// shape, a time range not covering the simulation) is an InputError naming file, key and range.
//
//   [orbits]                                   [orbits]
//   kind = "oem"                               kind = "keplerian"
//   paths = ["sc1.oem", "sc2.oem", "sc3.oem"]  arm_length = 2.5e9      # m
//   frame = "ecliptic"        # or "file"      semi_major_axis = 1.495978707e11
//   epoch = "2036-12-09T00:00:29.327664"       lambda1 = 0.0           # rad
//   shapiro = false                            m1 = 0.0                # rad, at t_init
//                                              t_init = 0.0            # s
//   [orbits]                                   shapiro = false
//   kind = "lisa-orbits-file"
//   path = "orbits.h5"                         [orbits]
//   epoch = 0.0     # optional: file t0 default  kind = "static"
//                                              arm_length = 2.5e9
#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "orbits/keplerian_orbits.hpp"
#include "orbits/oem_orbits.hpp"

namespace ttlsim::orbits {

struct OrbitsConfig {
  std::string kind = "keplerian";
  KeplerianParameters keplerian;            // kind = keplerian (arm_length also for static)
  std::string path;                         // kind = lisa-orbits-file
  std::string file_image;                   // kind = lisa-orbits-file: the file's bytes, when read elsewhere
  std::optional<double> epoch;              // kind = lisa-orbits-file: simulation time 0 [s]
  std::array<std::string, 3> oem_paths;     // kind = oem, spacecraft 1, 2, 3
  std::array<std::string, 3> oem_texts;     // kind = oem: the files' content, when read elsewhere
  std::string oem_epoch = paper_t0_tcb;     // kind = oem: simulation time 0 (TCB)
  OemFrame oem_frame = OemFrame::ecliptic;  // kind = oem
  bool shapiro = false;                     // keplerian, oem
};

// Parse and validate an [orbits] table; relative paths are resolved against base_dir; `where`
// names the table in messages (e.g. "scenario.toml [orbits]").
OrbitsConfig orbits_config_from_toml(const toml::table& table, const std::filesystem::path& base_dir,
                                     const std::string& where);

std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& config);
// As above, and require the orbits to cover the simulation [t0, t1] (InputError otherwise).
std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& config, double t0, double t1);

}  // namespace ttlsim::orbits
