#pragma once
// A representative closed-loop driver for integrator comparisons: PD attitude control of the
// spacecraft and both MOSAs, PD electrostatic suspension of both test masses, PD thrust on the
// spacecraft position, sinusoidal disturbances of realistic size (angles ~1e-7…1e-6 rad), a slowly
// varying orbital rate and breathing angle. Inputs are recomputed from the state at every step and
// held over it, as in the closed loop; this is test scaffolding, not the DFACS design.
#include <algorithm>
#include <cmath>

#include "dynamics/spacecraft_plant.hpp"

namespace ttlsim::testing {

using dynamics::ActuationInput;
using dynamics::Mat3;
using dynamics::OrbitInput;
using dynamics::PlantState;
using dynamics::Vec3;

inline PlantParameters representative_parameters() {
  PlantParameters p;
  p.spacecraft.mass = 2000.0;
  const Mat3 tilt = dynamics::cardan_matrix(Vec3(0.05, -0.03, 0.02));
  p.spacecraft.inertia = tilt.transpose() * Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal() * tilt;
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.0).asDiagonal();
  p.mosa.housing_radius = 0.6;
  p.mosa.housing_z = 0.0;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  p.test_mass.stiffness = -1e-6;
  return p;
}

inline OrbitInput representative_orbit(double t) {
  const double rate = 2.0 * M_PI / 3.15581e7, w = 2.0 * M_PI / 1e5;
  OrbitInput o;
  o.omega_OJ = rate * Vec3(0.01 * std::sin(w * t), 0.0, 1.0);
  o.omega_dot_OJ = rate * Vec3(0.01 * w * std::cos(w * t), 0.0, 0.0);
  o.T_OJ = dynamics::rot_z(rate * t);
  o.breathing_angle = M_PI / 3.0 + 0.01 * std::sin(2.0 * M_PI * t / 86400.0);
  return o;
}

inline ActuationInput representative_input(const PlantState& x, double t, const PlantParameters& p) {
  using namespace dynamics;
  const double wa = 2.0 * M_PI * 0.03, wt = 2.0 * M_PI * 0.01;  // loop bandwidths [rad/s]
  const double kp = wa * wa, kd = 1.4 * wa, kpt = wt * wt, kdt = 1.4 * wt;
  ActuationInput u;
  const Vec3 dist(std::sin(2.0 * M_PI * 0.043 * t), std::cos(2.0 * M_PI * 0.021 * t),
                  std::sin(2.0 * M_PI * 0.007 * t));
  u.thrust_torque = -p.spacecraft.inertia * (kp * sc_alpha(x) + kd * sc_omega(x)) + 1e-6 * dist;
  const Mat3 t_bo = T_BO(sc_alpha(x));
  u.thrust_force = -p.spacecraft.mass * t_bo * (kpt * sc_position(x) + kdt * sc_velocity(x)) + 1e-5 * dist;
  for (std::size_t i = 0; i < 2; ++i) {
    u.mosa_torque[i] = -p.mosa.inertia * (kp * mosa_alpha(x, i) + kd * mosa_omega(x, i)) + 1e-9 * dist;
    const Mat3 t_hb =
        T_HB(mosa_alpha(x, i), half_breathing_angle(i, representative_orbit(t).breathing_angle));
    u.tm_force[i] =
        -p.test_mass.mass * t_hb * (kpt * tm_position(x, i) + kdt * tm_velocity(x, i)) + 1e-12 * dist;
  }
  return u;
}

struct Disagreement {
  double worst = 0.0;      // max over blocks of max_t |x_fast − x_arkode| / max_t |x_arkode|
  double min_scale = 0.0;  // smallest block scale max_t |x_arkode| (> 0: every block was excited)
  double max_angle = 0.0;  // largest spacecraft/MOSA angle [rad] (the loop stayed in small angles)
};

// Runs both integrators through the representative loop and compares them per 3-vector block.
inline Disagreement worst_block_disagreement(long steps) {
  using namespace dynamics;
  const auto p = representative_parameters();
  SpacecraftPlant fast(p, {}, Integrator::rkf45), ref(p, {}, Integrator::arkode);
  PlantState x0 = PlantState::Zero();
  sc_alpha(x0) = Vec3(1e-6, -2e-6, 1.5e-6);
  mosa_alpha(x0, 0) = Vec3(0.0, 1e-7, -2e-7);
  tm_position(x0, 1) = Vec3(1e-8, 0.0, -1e-8);
  fast.reset(x0);
  ref.reset(x0);
  Eigen::Matrix<double, n_state, 1> max_abs = Eigen::Matrix<double, n_state, 1>::Zero();
  Eigen::Matrix<double, n_state, 1> max_diff = max_abs;
  for (long k = 0; k < steps; ++k) {
    const double t = ref.time();
    const OrbitInput o = representative_orbit(t);
    fast.step(representative_input(fast.state(), t, p), o);
    ref.step(representative_input(ref.state(), t, p), o);
    max_abs = max_abs.cwiseMax(ref.state().cwiseAbs());
    max_diff = max_diff.cwiseMax((fast.state() - ref.state()).cwiseAbs());
  }
  Disagreement d;
  d.min_scale = max_abs.maxCoeff();
  for (int b = 0; b < n_state; b += 3) {
    const double scale = max_abs.segment<3>(b).maxCoeff();
    d.min_scale = std::min(d.min_scale, scale);
    if (scale > 0.0) d.worst = std::max(d.worst, max_diff.segment<3>(b).maxCoeff() / scale);
  }
  d.max_angle = std::max({max_abs.segment<3>(layout::sc_alpha).maxCoeff(),
                          max_abs.segment<3>(layout::mosa_alpha(0)).maxCoeff(),
                          max_abs.segment<3>(layout::mosa_alpha(1)).maxCoeff()});
  return d;
}

}  // namespace ttlsim::testing
