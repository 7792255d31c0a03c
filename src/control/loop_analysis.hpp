#pragma once
// Linear analysis of the DFACS loops from the same matrices the simulation uses ([dfacs] of the
// parameter file): discrete open loop L(z) = K(z)·Act(z)·P_zoh(z) per axis, closed-loop poles,
// stability margins, and the predicted noise transfer (paper Results: Jitter Shapes):
//   angle = P/(1+L)·(actuation noise) − L/(1+L)·(readout noise)   (per axis, generalised to MIMO).
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "control/dfacs_config.hpp"
#include "control/linear_plant.hpp"
#include "control/state_space.hpp"

namespace ttlsim::control {

// One plant and the loops acting on it (their outputs stacked in the plant's input order).
struct LoopModel {
  DiscretePlant plant;
  std::vector<LoopId> loops;
  std::vector<Eigen::Index> axis_offset;  // first stacked axis of each loop
  StateSpace controller;                  // block-diagonal over the loops
  StateSpace actuation;                   // block-diagonal over the loops
  Eigen::MatrixXd input_matrix;           // stacked: n_axes_total × n_raw
  Eigen::MatrixXd output_matrix;          // plant inputs × actuation outputs
  Eigen::MatrixXd noise_matrix;           // plant inputs × actuation noise channels
  Eigen::VectorXd actuation_noise_asd;    // per noise channel
  Eigen::VectorXd sensor_noise_asd;       // per raw channel (white readout / sensing noise)
  double fs = 0.0;
  Eigen::Index n_axes() const { return input_matrix.rows(); }
};

// Spacecraft attitude + MOSA loops on the angular plant; drag-free + suspension on the
// translational plant. Sensor noise: DWS (dws_eta, dws_phi) resp. (ifo_x, grs_y, grs_z) per test mass.
LoopModel angular_model(const DfacsConfig& cfg, const AnalysisParameters& p);
LoopModel translational_model(const DfacsConfig& cfg, const AnalysisParameters& p);

// Return ratio at the controller input, L = M_in·P·M_out·Act·K (n_axes × n_axes), at frequency f.
Eigen::MatrixXcd return_ratio(const LoopModel& m, double f);
// SISO loop broken at one stacked axis with every other axis closed.
std::complex<double> loop_at_a_time(const LoopModel& m, double f, Eigen::Index axis);

struct AxisMargins {
  LoopId loop = LoopId::attitude;
  Eigen::Index axis = 0;                   // axis within the loop
  std::vector<double> gain_crossover_hz;   // |L| = 1
  std::vector<double> phase_crossover_hz;  // arg L = −180°
  double phase_margin_deg = 0.0;           // smallest over the gain crossovers
  double gain_margin_db = 0.0;             // smallest |20 log10 |L|| over the phase crossovers
};
// Margins of every axis (searched on 1 µHz … fs/2, crossings refined by bisection).
std::vector<AxisMargins> stability_margins(const LoopModel& m);

struct ClosedLoopPoles {
  Eigen::VectorXcd reachable;    // z-plane poles of the part the actuators and noises move
  Eigen::VectorXcd unreachable;  // poles of the plant states no input moves (MOSA common mode)
};
// Throws NumericalError if a state declared unreachable is in fact driven.
ClosedLoopPoles closed_loop_poles(const LoopModel& m);
// The full closed-loop state matrix, states (plant, controllers, actuation).
Eigen::MatrixXd closed_loop_matrix(const LoopModel& m);

// Predicted one-sided ASDs from the white actuation and sensor noises of the model.
// Channels: plant truth outputs (names from the plant), measured raw sensors (raw + noise), then the
// controller inputs input_matrix·(raw + noise) named "<loop>_<axis>".
struct NoisePrediction {
  std::vector<double> f;
  std::vector<std::string> names;
  Eigen::MatrixXd asd;                                    // f.size() × names.size()
  Eigen::VectorXd column(const std::string& name) const;  // throws std::out_of_range
};
NoisePrediction predict_noise(const LoopModel& m, const std::vector<double>& f);

}  // namespace ttlsim::control
