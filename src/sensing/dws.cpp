#include "sensing/dws.hpp"

#include <array>
#include <cmath>

#include "dynamics/frames.hpp"

namespace ttlsim::sensing {

namespace {

using dynamics::cos_minus_1;
using dynamics::sin_cos;

// D = T_x(a)ᵀ − 1, T_y(a)ᵀ − 1, T_z(a)ᵀ − 1 (see dynamics/rotations.hpp for T_x, T_y, T_z).
Mat3 dx_t(double a) {
  const double s = sin_cos(a).s, cm = cos_minus_1(a);
  Mat3 d;
  d << 0.0, 0.0, 0.0, 0.0, cm, -s, 0.0, s, cm;
  return d;
}
Mat3 dy_t(double a) {
  const double s = sin_cos(a).s, cm = cos_minus_1(a);
  Mat3 d;
  d << cm, 0.0, s, 0.0, 0.0, 0.0, -s, 0.0, cm;
  return d;
}
Mat3 dz_t(double a) {
  const double s = sin_cos(a).s, cm = cos_minus_1(a);
  Mat3 d;
  d << cm, -s, 0.0, s, cm, 0.0, 0.0, 0.0, 0.0;
  return d;
}

}  // namespace

namespace {
Vec3 compute_pointing_direction(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing);
}  // namespace

// The closed loop evaluates each MOSA's pointing several times per step with the same state (DWS
// readout, then the noise-free outputs and their rates): a two-entry per-thread memo of the last
// arguments returns the stored bits for a repeated call, so it changes no result.
Vec3 pointing_direction(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing) {
  struct Entry {
    std::array<double, 6> arg{};
    Vec3 v = Vec3::Zero();
    bool used = false;
  };
  struct Memo {
    std::array<Entry, 2> entry;
    int next = 0;
  };
  thread_local Memo memo;
  const std::array<double, 6> arg = {alpha_sc(0), alpha_sc(1), alpha_sc(2), eta_i, phi_i, half_breathing};
  for (const Entry& e : memo.entry)
    if (e.used && e.arg == arg) return e.v;
  Entry& e = memo.entry[static_cast<std::size_t>(memo.next)];
  e = {arg, compute_pointing_direction(alpha_sc, eta_i, phi_i, half_breathing), true};
  memo.next ^= 1;
  return e.v;
}

namespace {
Vec3 compute_pointing_direction(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing) {
  // T_OB − 1 = [T_x(Θ)T_y(H)T_z(Φ)]ᵀ − 1 = (1 + D_z)(1 + D_y)(1 + D_x) − 1, accumulated in small parts.
  const Mat3 d_z = dz_t(alpha_sc(2)), d_y = dy_t(alpha_sc(1)), d_x = dx_t(alpha_sc(0));
  const Mat3 p = d_z + d_y + d_z * d_y;
  const Mat3 m = p + d_x + p * d_x;
  // T_z(φ_b) T_OB T_z(φ_b)ᵀ = 1 + T_z(φ_b) M T_z(φ_b)ᵀ, using T_z(φ_b + φ_i)ᵀ = T_z(φ_b)ᵀ T_z(φ_i)ᵀ.
  const Mat3 r = dynamics::rot_z(half_breathing);
  const Mat3 a = r * m * r.transpose();
  // b = (T_z(φ_i)ᵀ T_y(η_i)ᵀ − 1)·e_x = (cos φ cos η − 1, sin φ cos η, −sin η).
  const dynamics::SinCos e = sin_cos(eta_i), ph = sin_cos(phi_i);
  const Vec3 b(cos_minus_1(phi_i) * e.c + cos_minus_1(eta_i), ph.s * e.c, -e.s);
  // v = (1 + A)(e_x + b) = e_x + b + A(e_x + b).
  const Vec3 u(1.0 + b(0), b(1), b(2));
  const Vec3 au = a * u;
  return {1.0 + (b(0) + au(0)), b(1) + au(1), b(2) + au(2)};
}
}  // namespace

DwsAngles dws_nonlinear(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing) {
  const Vec3 v = pointing_direction(alpha_sc, eta_i, phi_i, half_breathing);
  return {-std::asin(v(2)), std::atan2(v(1), v(0))};
}

DwsAngles dws_first_order(const Vec3& alpha_sc, double eta_i, double phi_i, double half_breathing) {
  return {eta_i + alpha_sc(1) * std::cos(half_breathing) - alpha_sc(0) * std::sin(half_breathing),
          alpha_sc(2) + phi_i};
}

DwsReadout dws_readout(const dynamics::PlantState& x, double breathing_angle, const DwsNoise& noise) {
  DwsReadout r;
  const Vec3 alpha_sc = dynamics::sc_alpha(x);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 m = dynamics::mosa_alpha(x, i);
    const DwsAngles d =
        dws_nonlinear(alpha_sc, m(1), m(2), dynamics::half_breathing_angle(i, breathing_angle));
    r.truth[i] = d;
    r.mosa[i] = {d.eta + noise.mosa[i].eta, d.phi + noise.mosa[i].phi};
  }
  return r;
}

DwsAngles dws_rates(const dynamics::PlantState& x, std::size_t local, double breathing_angle) {
  return dws_rates(x, local, breathing_angle, dynamics::T_BO(dynamics::sc_alpha(x)));
}

DwsAngles dws_rates(const dynamics::PlantState& x, std::size_t local, double breathing_angle,
                    const Mat3& t_bo) {
  const double half = dynamics::half_breathing_angle(local, breathing_angle);
  const Vec3 alpha_sc = dynamics::sc_alpha(x), alpha_m = dynamics::mosa_alpha(x, local);
  const Vec3 w = dynamics::sc_omega(x), wm = dynamics::mosa_omega(x, local);
  const Mat3 t_bh = dynamics::T_HB(alpha_m, half).transpose();
  const Vec3 d = t_bh.col(0);  // T_BHi e_x
  const Vec3 vdot =
      dynamics::rot_z(half) * (t_bo.transpose() * (w.cross(d) + t_bh * Vec3(0.0, wm(2), -wm(1))));
  const Vec3 v = pointing_direction(alpha_sc, alpha_m(1), alpha_m(2), half);
  return {-vdot(2) / std::sqrt(1.0 - v(2) * v(2)),
          (v(0) * vdot(1) - v(1) * vdot(0)) / (v(0) * v(0) + v(1) * v(1))};
}

DwsControlInputs controller_combinations(const DwsReadout& r) {
  const DwsAngles& m1 = r.mosa[0];
  const DwsAngles& m2 = r.mosa[1];
  return {m2.eta - m1.eta, (m1.eta + m2.eta) / std::sqrt(3.0), 0.5 * (m1.phi + m2.phi), m1.phi - m2.phi};
}

double white_sigma(double asd, double fs) { return asd * std::sqrt(0.5 * fs); }

}  // namespace ttlsim::sensing
