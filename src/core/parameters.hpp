#pragma once
// Physical parameters of the plant and every App. A noise level, read from the one parameter file
// (default params/lisa.toml; docs/architecture.md). SI units throughout. Values and their sources
// are documented in docs/physics-model/dynamics.md and sensing.md.
//
// The loader validates every key of the sections it owns ([spacecraft], [mosa], [test_mass],
// [noise.sensing], [noise.actuation], [noise.instrument]): a missing key, a wrong type, a value out
// of range or an unknown key is an InputError naming the file, the key and the allowed range. The
// [dfacs] table belongs to the controller (parsed separately by control/) and is skipped here; any
// other unknown top-level key is an error.
#include <Eigen/Core>
#include <filesystem>
#include <string>

namespace ttlsim {

struct SpacecraftParameters {
  double mass = 0.0;                                  // m_B [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // I_sc about B, B frame [kg·m²]
};

struct MosaParameters {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // I_mo about Q_i, H_i frame [kg·m²]
  double housing_radius = 0.0;                        // |r_H/B| projected on the B x–y plane [m]
  double housing_z = 0.0;                             // z component of r_H/B in B [m]
  // Mount of θ_i (roll about H_i x) and η_i (about H_i y): torque −k·angle − c·ω about that axis;
  // and of the MOSA common mode c = (φ_1 + φ_2)/2, which the symmetric mechanism (t_H1 = −t_H2)
  // cannot move: torque −k·c − c·ċ about z on each MOSA (the opening φ_1 − φ_2 stays free).
  // Zero = a free axis.
  double hinge_stiffness_theta = 0.0, hinge_stiffness_eta = 0.0,
         hinge_stiffness_phi_common = 0.0;                                                    // [N·m/rad]
  double hinge_damping_theta = 0.0, hinge_damping_eta = 0.0, hinge_damping_phi_common = 0.0;  // [N·m·s/rad]
};

struct TestMassParameters {
  double mass = 0.0;       // m_tm [kg]
  double side = 0.0;       // cube edge [m]
  double stiffness = 0.0;  // K per unit mass [1/s²]; ẍ = … − K·x, so K < 0 is destabilising
  // The cross-coupling terms of the TM relative EOM named in Results: Exp. 2, −Σf_B/m_B and
  // −ω̇_B/J × r_H/B (the spacecraft's force and angular acceleration seen by the TM). false is a study
  // switch: the TMs then move with their housings instead of falling freely.
  bool coupling = true;
};

struct PlantParameters {
  SpacecraftParameters spacecraft;
  MosaParameters mosa;
  TestMassParameters test_mass;
};

// One-sided white ASDs of the sensing channels (paper App. A, Table "noises").
struct SensingNoise {
  double ifo_x = 0.0;      // TM longitudinal, local IFO [m/√Hz]
  double ifo_eta = 0.0;    // TM η, local IFO [rad/√Hz]
  double ifo_phi = 0.0;    // TM φ, local IFO [rad/√Hz]
  double grs_x = 0.0;      // [m/√Hz]
  double grs_y = 0.0;      // [m/√Hz]
  double grs_z = 0.0;      // [m/√Hz]
  double grs_theta = 0.0;  // [rad/√Hz]
  double dws_eta = 0.0;    // DWS readout η [rad/√Hz]
  double dws_phi = 0.0;    // DWS readout φ [rad/√Hz]
};

// One-sided white ASDs of the actuation channels (paper App. A, Table "noises").
struct ActuationNoise {
  double thrust_x = 0.0, thrust_y = 0.0, thrust_z = 0.0;          // [N/√Hz]
  double torque_theta = 0.0, torque_eta = 0.0, torque_phi = 0.0;  // [N·m/√Hz]
  double grs_fy = 0.0, grs_fz = 0.0;                              // [N/√Hz]
  double grs_t_theta = 0.0, grs_t_eta = 0.0, grs_t_phi = 0.0;     // [N·m/√Hz]
  double mosa_t_phi = 0.0;                                        // [N·m/√Hz]
};

// Instrument noise levels (paper App. A text); the spectral shapes are applied by instrument/.
struct InstrumentNoise {
  double laser = 0.0;     // [Hz/√Hz]
  double oms_isi = 0.0;   // [m/√Hz]
  double oms_tmi = 0.0;   // [m/√Hz]
  double oms_rfi = 0.0;   // [m/√Hz]
  double backlink = 0.0;  // [m/√Hz]
  double testmass = 0.0;  // [m/s²/√Hz]
};

struct Parameters {
  PlantParameters plant;
  SensingNoise sensing;
  ActuationNoise actuation;
  InstrumentNoise instrument;
  std::filesystem::path source;  // the file these values came from
};

// Reads and validates a parameter file; throws InputError (file, key, allowed range) on bad input.
Parameters load_parameters(const std::filesystem::path& path);
// The bytes of a parameter file (InputError when it is missing or unreadable).
std::string read_parameter_file(const std::filesystem::path& path);
// Validates parameter text read elsewhere; `file` names it in messages.
Parameters parse_parameters(const std::string& text, const std::string& file);

// The default parameter file: $TTLSIM_PARAMS if set (it must exist), else params/lisa.toml of the
// installation or the source tree (core/data_roots.hpp). InputError listing the candidates otherwise.
std::filesystem::path default_parameter_path();

}  // namespace ttlsim
