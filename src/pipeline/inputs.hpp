#pragma once
// The files a LISA-pipeline simulation reads besides its scenario keys — the parameter file and the
// orbit files — resolved into content (pipeline/task_spec.hpp, ResolvedInputs). Resolution happens
// once per distinct simulation at plan time; simulate() then reads only the content, so a task's
// result and keys depend on what the files hold, never on where they are.
//
//   content  "parameters"            the parameter file's bytes
//            "orbits.sc1" … "sc3"    the three OEM files' bytes (orbits = "esa-trailing")
//   identity "parameters"            canonical parameter text (core/toml_canonical.hpp)
//            "orbits"                the orbit model and its parameters
//            "orbits.sc1" … "sc3"    the OEM files' bytes
#include <filesystem>
#include <memory>

#include "control/dfacs_config.hpp"
#include "core/parameters.hpp"
#include "orbits/orbits.hpp"
#include "orbits/orbits_factory.hpp"
#include "pipeline/lisa_config.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::pipeline {

// Reads the parameter file (params, else default_parameter_path()) and the orbit files of cfg, and
// checks that they parse; InputError naming the file and key otherwise.
ResolvedInputs resolve_inputs(const SimConfig& cfg);

// The physical parameters and controller from resolved content.
Parameters parameters_of(const ResolvedInputs& in);
control::DfacsConfig dfacs_of(const ResolvedInputs& in);
// The orbits of cfg from resolved content, covering [t0, t1].
std::unique_ptr<orbits::Orbits> orbits_of(const SimConfig& cfg, const ResolvedInputs& in, double t0,
                                          double t1);

// The folder of the ESA trailing OEM files: orbits_dir, else $TTLSIM_ORBITS_DIR, else
// data/orbits/esa-crema-2p0-trailing of the installation or of the source tree; InputError naming
// the folders tried when the three files are not there.
std::filesystem::path esa_orbits_dir(const SimConfig& cfg);
// Where the orbits of cfg.orbits come from (keplerian, static, or the ESA trailing OEM files).
orbits::OrbitsConfig orbits_config(const SimConfig& cfg);

}  // namespace ttlsim::pipeline
