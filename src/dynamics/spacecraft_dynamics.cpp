#include "dynamics/spacecraft_dynamics.hpp"

#include <Eigen/LU>

namespace ttlsim::dynamics {

SpacecraftDynamics::SpacecraftDynamics(const PlantParameters& p, DynamicsOptions options)
    : p_(p),
      options_(options),
      i_sc_(p.spacecraft.inertia),
      i_mo_(p.mosa.inertia),
      inv_i_sc_(p.spacecraft.inertia.inverse()),
      inv_i_mo_(p.mosa.inertia.inverse()),
      r_h_{housing_position(0, p.mosa.housing_radius, p.mosa.housing_z),
           housing_position(1, p.mosa.housing_radius, p.mosa.housing_z)} {}

namespace {
// The 9 attitude angles of x in AngleCache order.
std::array<double, 9> attitude_angles(const PlantState& x, const std::array<double, n_mosa_per_sc>& half) {
  const Vec3 a = sc_alpha(x), m0 = mosa_alpha(x, 0), m1 = mosa_alpha(x, 1);
  return {a(0), a(1), a(2), m0(0), m0(1), m0(2) + half[0], m1(0), m1(1), m1(2) + half[1]};
}
}  // namespace

StepInputs SpacecraftDynamics::step_inputs(double t0, const ActuationInput& act, const OrbitInput& orbit,
                                           const PlantState& x0) {
  StepInputs in;
  in.t0 = t0;
  in.omega_O = orbit.T_OJ * orbit.omega_OJ;
  in.omega_dot_O = orbit.T_OJ * orbit.omega_dot_OJ;
  for (std::size_t i = 0; i < n_mosa_per_sc; ++i)
    in.half_breathing[i] = half_breathing_angle(i, orbit.breathing_angle);
  in.act = act;
  in.angles.angle = attitude_angles(x0, in.half_breathing);
  // φ_b^± + φ_i (k = 5, 8) from the small φ_i and the step's φ_b^± (angle addition: the sum is not
  // small); the other seven angles directly.
  for (std::size_t k = 0; k < in.angles.angle.size(); ++k) {
    const std::size_t i = k < 3 ? 0 : (k - 3) / 3;
    in.angles.trig[k] =
        k == 5 || k == 8 ? sin_cos_sum(sin_cos(x0(layout::mosa_alpha(i) + 2)), sin_cos(in.half_breathing[i]))
                         : sin_cos(in.angles.angle[k]);
  }
  return in;
}

PlantState SpacecraftDynamics::derivative(const StepInputs& in, double t, const PlantState& x) const {
  PlantState dx;

  // Sines and cosines of the attitude angles, expanded about the start of the step.
  const std::array<double, 9> ang = attitude_angles(x, in.half_breathing);
  std::array<SinCos, 9> sc;
  for (std::size_t k = 0; k < ang.size(); ++k)
    sc[k] = sin_cos_near(ang[k], in.angles.angle[k], in.angles.trig[k]);

  // Spacecraft attitude, Eq. (eom-sc-attitude). Ω = T_BO T_OJ ω_O/J^J is the orbital-frame rate in B.
  const Vec3 w = sc_omega(x);
  const Mat3 t_bo = cardan_matrix(sc[0], sc[1], sc[2]);
  const Vec3 omega_o = in.omega_O + (t - in.t0) * in.omega_dot_O;
  const Vec3 big_omega = t_bo * omega_o;
  const Vec3 big_omega_dot_in = t_bo * in.omega_dot_O;  // T_BO T_OJ ω̇_O/J^J
  const Vec3 i_w = i_sc_ * w;
  const Vec3 i_big_omega = i_sc_ * big_omega;

  // Reaction of the electrostatic forces on the spacecraft (the TM force in B, with opposite sign).
  std::array<Mat3, n_mosa_per_sc> t_hb;
  std::array<Vec3, n_mosa_per_sc> f_tm_b;
  Vec3 f_sc = in.act.thrust_force;
  for (std::size_t i = 0; i < n_mosa_per_sc; ++i) {
    t_hb[i] = cardan_matrix(sc[3 + 3 * i], sc[4 + 3 * i], sc[5 + 3 * i]);  // T_HiB
    f_tm_b[i] = t_hb[i].transpose() * in.act.tm_force[i];
    f_sc -= f_tm_b[i];
  }

  const Vec3 lhs_terms = i_sc_ * big_omega.cross(w)  // I [Ω] × ω
                         + w.cross(i_w)              // ω × [I ω]
                         - i_big_omega.cross(w)      // − [I Ω] × ω
                         + big_omega.cross(i_w);     // [Ω] × I ω
  const Vec3 rhs_terms = in.act.thrust_torque - i_sc_ * big_omega_dot_in - big_omega.cross(i_big_omega);
  const Vec3 w_dot = inv_i_sc_ * (rhs_terms - lhs_terms);
  sc_alpha(dx) = cardan_rates(sc[0], sc[1], w);
  sc_omega(dx) = w_dot;

  // Translation of B relative to the origin of O (the ideal, free-falling orbit), in O: the rotating-
  // frame terms of O (Coriolis, centrifugal, Euler) with O's rate ω_O/J^O.
  const Vec3 r = sc_position(x);
  const Vec3 v = sc_velocity(x);
  sc_position(dx) = v;
  sc_velocity(dx) = t_bo.transpose() * f_sc / p_.spacecraft.mass - 2.0 * omega_o.cross(v) -
                    omega_o.cross(omega_o.cross(r)) - in.omega_dot_O.cross(r);

  // MOSAs, Eq. (eom-mosa-attitude): its three gyroscopic terms all cross I_mo ω_Hi, so they are
  // summed as (ω_Hi + T_HiB ω_B/O + T_HiB Ω) × I_mo ω_Hi. Σt_Hi^rel = the actuation torque plus the
  // mount (params [mosa] hinge_*): −k_θ θ_i − c_θ ω_x, −k_η η_i − c_η ω_y, and about z the same
  // torque on both MOSAs from the common mode (φ_1 + φ_2)/2, which leaves φ_1 − φ_2 free.
  const auto& mo = p_.mosa;
  const int a0 = layout::mosa_alpha(0), a1 = layout::mosa_alpha(1);
  const int w0 = layout::mosa_omega(0), w1 = layout::mosa_omega(1);
  const double common = -mo.hinge_stiffness_phi_common * (0.5 * (x(a0 + 2) + x(a1 + 2))) -
                        mo.hinge_damping_phi_common * (0.5 * (x(w0 + 2) + x(w1 + 2)));
  for (std::size_t i = 0; i < n_mosa_per_sc; ++i) {
    const Vec3 wm = mosa_omega(x, i);
    const Vec3 i_wm = i_mo_ * wm;
    const Vec3 gyro = (wm + t_hb[i] * (w + big_omega)).cross(i_wm);
    const int a = layout::mosa_alpha(i);
    const Vec3 mount(-mo.hinge_stiffness_theta * x(a) - mo.hinge_damping_theta * wm(0),
                     -mo.hinge_stiffness_eta * x(a + 1) - mo.hinge_damping_eta * wm(1), common);
    mosa_alpha(dx, i) = cardan_rates(sc[3 + 3 * i], sc[4 + 3 * i], wm);
    mosa_omega(dx, i) = inv_i_mo_ * (in.act.mosa_torque[i] + mount - gyro);
  }

  // Test masses relative to their housings, in B (rotating frame with the total rate ω_B/J = ω + Ω):
  //   ẍ = F_tm/m_tm − F_sc/m_B − ω̇_B/J × (r_H + x) − ω_B/J × (ω_B/J × (r_H + x)) − 2 ω_B/J × ẋ − K x
  // with d/dt(Ω in B) = −ω × Ω + T_BO ω̇_O/J^O.
  const Vec3 w_tot = w + big_omega;
  const Vec3 w_tot_dot = w_dot - w.cross(big_omega) + big_omega_dot_in;
  const Vec3 a_sc = f_sc / p_.spacecraft.mass;
  for (std::size_t i = 0; i < n_mosa_per_sc; ++i) {
    const Vec3 xi = tm_position(x, i);
    const Vec3 vi = tm_velocity(x, i);
    const Vec3 arm = r_h_[i] + xi;
    Vec3 a = f_tm_b[i] / p_.test_mass.mass - p_.test_mass.stiffness * xi - w_tot.cross(w_tot.cross(arm)) -
             2.0 * w_tot.cross(vi) - w_tot_dot.cross(xi);
    if (options_.tm_coupling && p_.test_mass.coupling) a -= a_sc + w_tot_dot.cross(r_h_[i]);
    tm_position(dx, i) = vi;
    tm_velocity(dx, i) = a;
  }
  return dx;
}

}  // namespace ttlsim::dynamics
