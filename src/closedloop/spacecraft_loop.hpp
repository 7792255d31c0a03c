#pragma once
// One spacecraft's closed loop (paper Methods: Closed-Loop Simulation): at each 1/16 s step the
// sensors read the state x(t_k) (non-linear DWS with the breathing angle of this instant, IFO and
// GRS), the four DFACS loops compute their outputs (control/, one-sample actuation delay), the
// white actuation noise is added, and the plant integrates to t_{k+1} with these forces and torques
// held. Noise samples are passed in by the caller (white, σ = ASD·√(fs/2)); all zero = noise-free.
#include <Eigen/Core>
#include <array>

#include "control/dfacs_config.hpp"
#include "control/loop.hpp"
#include "dynamics/spacecraft_plant.hpp"
#include "sensing/dws.hpp"
#include "sensing/test_mass_sensors.hpp"

namespace ttlsim::closedloop {

// Noise samples of one step.
struct StepNoise {
  sensing::DwsNoise dws;                                // readout noise of the four DWS angles [rad]
  std::array<sensing::TestMassNoise, 2> tm;             // IFO / GRS sensing noise per MOSA
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();     // attitude loop channels (torque Θ, H, Φ) [N·m]
  double mosa_torque = 0.0;                             // MOSA mechanism t_φ (enters as +t, −t) [N·m]
  Eigen::Vector3d thrust = Eigen::Vector3d::Zero();     // drag-free channels (thrust X, Y, Z) [N]
  Eigen::Vector4d grs_force = Eigen::Vector4d::Zero();  // suspension channels (f_y1, f_z1, f_y2, f_z2) [N]
};

// Guidance references summed into each loop's reference (maneuvers inject here).
struct Guidance {
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();    // (Θ^dws, H^dws, Φ^dws) [rad]
  double mosa = 0.0;                                     // φ1^dws − φ2^dws [rad]
  Eigen::Vector3d drag_free = Eigen::Vector3d::Zero();   // (x1, x2, (z1 + z2)/2) [m]
  Eigen::Vector3d suspension = Eigen::Vector3d::Zero();  // (y1, y2, z1 − z2) [m]
};

// What the sensors read at the start of the last step (inputs of the controllers).
struct Readout {
  sensing::DwsReadout dws;
  std::array<sensing::TestMassReadout, 2> tm;
};

class SpacecraftLoop {
 public:
  SpacecraftLoop(const PlantParameters& plant, const control::DfacsConfig& dfacs,
                 dynamics::DynamicsOptions options = {},
                 dynamics::Integrator integrator = dynamics::Integrator::rkf45);

  // Plant state at t0; controllers and actuation blocks restart from zero.
  void reset(const dynamics::PlantState& x0, double t0 = 0.0);

  // One step from time() to time() + 1/fs; `orbit` holds the orbital quantities at time().
  void step(const dynamics::OrbitInput& orbit, const StepNoise& noise = {}, const Guidance& guidance = {});

  const dynamics::PlantState& state() const { return plant_.state(); }
  double time() const { return plant_.time(); }
  const Readout& readout() const { return readout_; }
  // Forces and torques applied over the last step (noise included).
  const dynamics::ActuationInput& actuation() const { return act_; }
  const control::Dfacs& dfacs() const { return dfacs_; }

 private:
  dynamics::SpacecraftPlant plant_;
  control::Dfacs dfacs_;
  Readout readout_;
  dynamics::ActuationInput act_;
  Eigen::VectorXd raw_ang_, raw_tra_, out_att_, out_mosa_, out_df_, out_su_;
};

}  // namespace ttlsim::closedloop
