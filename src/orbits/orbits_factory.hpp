#pragma once
// Build orbits from a configuration: kind = "keplerian" | "static" | "lisa-orbits-file" | "oem", made
// from the scenario key `orbits` by the pipeline (pipeline/inputs.hpp). Bad input (unknown kind,
// missing file, missing dataset, wrong shape, a time range not covering the simulation) is an
// InputError naming the file and the range.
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

std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& config);
// As above, and require the orbits to cover the simulation [t0, t1] (InputError otherwise).
std::unique_ptr<Orbits> make_orbits(const OrbitsConfig& config, double t0, double t1);

}  // namespace ttlsim::orbits
