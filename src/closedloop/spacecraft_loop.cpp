#include "closedloop/spacecraft_loop.hpp"

#include <string>
#include <utility>

#include "core/error.hpp"

namespace ttlsim::closedloop {

SpacecraftLoop::SpacecraftLoop(const PlantParameters& plant, const control::DfacsConfig& dfacs,
                               dynamics::DynamicsOptions options, dynamics::Integrator integrator)
    : plant_(plant, options, integrator, 1.0 / dfacs.fs),
      dfacs_(dfacs),
      raw_ang_(control::n_raw_angular),
      raw_tra_(control::n_raw_translational),
      out_att_(3),
      out_mosa_(2),
      out_df_(3),
      out_su_(4) {
  // StepNoise has a fixed number of channels per loop: the [dfacs] noise matrices must match it.
  const std::array<std::pair<const control::Loop*, Eigen::Index>, 4> expected = {
      {{&dfacs_.attitude, 3}, {&dfacs_.mosa, 1}, {&dfacs_.drag_free, 3}, {&dfacs_.suspension, 4}}};
  for (const auto& [loop, n] : expected)
    if (loop->noise_matrix().cols() != n)
      throw InputError(std::string("[dfacs.") + control::loop_name(loop->id()) + ".noise_matrix] has " +
                       std::to_string(loop->noise_matrix().cols()) +
                       " noise channels, the closed loop expects " + std::to_string(n));
}

void SpacecraftLoop::reset(const dynamics::PlantState& x0, double t0) {
  plant_.reset(x0, t0);
  dfacs_.reset();
}

void SpacecraftLoop::step(const dynamics::OrbitInput& orbit, const StepNoise& n, const Guidance& g) {
  const dynamics::PlantState& x = plant_.state();
  // Sensing at t_k (Methods: Sensing; App. A table).
  readout_.dws = sensing::dws_readout(x, orbit.breathing_angle, n.dws);
  for (std::size_t i = 0; i < 2; ++i)
    readout_.tm[i] = sensing::test_mass_readout(x, i, orbit.breathing_angle, n.tm[i]);
  // Raw vectors in the layouts of control/dfacs_config.hpp.
  raw_ang_ << readout_.dws.mosa[0].eta, readout_.dws.mosa[0].phi, readout_.dws.mosa[1].eta,
      readout_.dws.mosa[1].phi;
  raw_tra_ << readout_.tm[0].ifo_x, readout_.tm[0].grs(1), readout_.tm[0].grs(2), readout_.tm[1].ifo_x,
      readout_.tm[1].grs(1), readout_.tm[1].grs(2);
  // Control and actuation (Methods: Control and Actuation), then the white actuation noise.
  dfacs_.attitude.step(raw_ang_, g.attitude, out_att_);
  dfacs_.mosa.step(raw_ang_, Eigen::Matrix<double, 1, 1>::Constant(g.mosa), out_mosa_);
  dfacs_.drag_free.step(raw_tra_, g.drag_free, out_df_);
  dfacs_.suspension.step(raw_tra_, g.suspension, out_su_);
  dfacs_.attitude.add_noise(n.torque, out_att_);
  dfacs_.mosa.add_noise(Eigen::Matrix<double, 1, 1>::Constant(n.mosa_torque), out_mosa_);
  dfacs_.drag_free.add_noise(n.thrust, out_df_);
  dfacs_.suspension.add_noise(n.grs_force, out_su_);
  act_.thrust_torque = out_att_;
  act_.thrust_force = out_df_;
  for (std::size_t i = 0; i < 2; ++i) {
    act_.mosa_torque[i] = dynamics::Vec3(0.0, 0.0, out_mosa_(static_cast<Eigen::Index>(i)));
    act_.tm_force[i] = dynamics::Vec3(0.0, out_su_(2 * static_cast<Eigen::Index>(i)),
                                      out_su_(2 * static_cast<Eigen::Index>(i) + 1));
  }
  // Plant from t_k to t_{k+1}, inputs held (Methods: Dynamics).
  plant_.step(act_, orbit);
}

}  // namespace ttlsim::closedloop
