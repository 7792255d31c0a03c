#pragma once
// The [dfacs] section of the parameter file: every DFACS loop's matrices (paper Methods: Control
// and Actuation; design in docs/physics-model/control.md, produced by scripts/design/design_dfacs.py).
//
// Per loop: e = guidance − input_matrix·raw; v = controller(e); u = actuation(v);
// physical output = output_matrix·u, to which the closed loop adds noise_matrix·n with n white of
// one-sided ASDs [noise.actuation].<noise_keys>.
//
// Raw input vectors (fixed layouts shared with closedloop/):
//   angular (attitude, mosa):            (η1^dws, φ1^dws, η2^dws, φ2^dws)          [rad]
//   translational (drag_free, suspension): (x1^ifo, y1^grs, z1^grs, x2^ifo, y2^grs, z2^grs),
//                                          test mass i relative to housing i, H_i frame [m]
// Physical outputs:
//   attitude:   torque on the spacecraft, B frame (t_x, t_y, t_z)                     [N·m]
//   mosa:       (t_H1, t_H2), torque about each MOSA's z axis (φ actuation)            [N·m]
//   drag_free:  thrust force on the spacecraft, B frame (F_x, F_y, F_z)                [N]
//   suspension: GRS forces on the test masses (f_y1, f_z1, f_y2, f_z2), H_i frames     [N]
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "control/state_space.hpp"

namespace ttlsim::control {

inline constexpr Eigen::Index n_raw_angular = 4;
inline constexpr Eigen::Index n_raw_translational = 6;

enum class LoopId : std::size_t { attitude = 0, mosa = 1, drag_free = 2, suspension = 3 };
inline constexpr std::array<LoopId, 4> all_loops = {LoopId::attitude, LoopId::mosa, LoopId::drag_free,
                                                    LoopId::suspension};
const char* loop_name(LoopId id);
Eigen::Index loop_raw_size(LoopId id);     // columns of input_matrix
Eigen::Index loop_output_size(LoopId id);  // rows of output_matrix

struct LoopConfig {
  LoopId id = LoopId::attitude;
  Eigen::MatrixXd input_matrix;   // n_axes × n_raw
  Eigen::MatrixXd output_matrix;  // n_out × n_act (actuation outputs)
  Eigen::MatrixXd noise_matrix;   // n_out × n_noise
  std::vector<std::string> noise_keys;
  std::vector<double> noise_asd;  // one-sided ASD per noise channel, from [noise.actuation]
  StateSpace controller;          // n_axes inputs → n_cmd outputs
  StateSpace actuation;           // n_cmd inputs → n_act outputs

  Eigen::Index n_axes() const { return input_matrix.rows(); }
};

struct DfacsConfig {
  double fs = 0.0;  // controller rate [Hz] (= physics rate, 16 Hz)
  std::array<LoopConfig, 4> loops;
  const LoopConfig& loop(LoopId id) const { return loops[static_cast<std::size_t>(id)]; }
};

// Reads [dfacs] (and the [noise.actuation] levels its loops name) from a parameter file.
// Unknown keys, missing keys, wrong shapes or types → InputError naming the file and the key.
DfacsConfig load_dfacs(const std::filesystem::path& file);
// Same from TOML text; `source` names the origin in error messages.
DfacsConfig parse_dfacs(std::string_view text, const std::string& source);

}  // namespace ttlsim::control
