#pragma once
// Rotation matrices and Cardan ZYX kinematics (paper: Methods: Dynamics, Methods: Sensing).
//
// Passive convention (paper, after Inchauspé et al. 2023): T_x(a) maps the components of a vector
// in a frame F to its components in the frame F' obtained by rotating F by +a (right-hand rule)
// about x; for a small angle T ≈ 1 − [a]×. Cardan angles α = (Θ, H, Φ) (roll, pitch, yaw) with the
// ZYX / 1-2-3 sequence: Φ about z first, then H about y, then Θ about x, so the transformation from
// the reference frame to the rotated one is T(α) = T_x(Θ)·T_y(H)·T_z(Φ) (e.g. T_BO = T(α_B/O)).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace ttlsim::dynamics {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

inline Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

inline Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

// T(α) = T_x(Θ)·T_y(H)·T_z(Φ), written out (reference-frame components → rotated-frame components).
inline Mat3 cardan_matrix(const Vec3& alpha) {
  const double ct = std::cos(alpha(0)), st = std::sin(alpha(0));
  const double ch = std::cos(alpha(1)), sh = std::sin(alpha(1));
  const double cp = std::cos(alpha(2)), sp = std::sin(alpha(2));
  Mat3 m;
  m << ch * cp, ch * sp, -sh,                                   //
      st * sh * cp - ct * sp, st * sh * sp + ct * cp, st * ch,  //
      ct * sh * cp + st * sp, ct * sh * sp - st * cp, ct * ch;
  return m;
}

// Cardan angles of a rotation matrix T = T_x(Θ)T_y(H)T_z(Φ) (|H| < π/2), the inverse of cardan_matrix.
inline Vec3 cardan_angles(const Mat3& t) {
  return {std::atan2(t(1, 2), t(2, 2)), -std::asin(t(0, 2)), std::atan2(t(0, 1), t(0, 0))};
}

// E(α) of the paper: ω (in the rotated frame) = E(α)·α̇.
inline Mat3 cardan_rate_matrix(const Vec3& alpha) {
  const double ct = std::cos(alpha(0)), st = std::sin(alpha(0));
  const double ch = std::cos(alpha(1)), sh = std::sin(alpha(1));
  Mat3 m;
  m << 1.0, 0.0, -sh, 0.0, ct, ch * st, 0.0, -st, ch * ct;
  return m;
}

// E(α)⁻¹: α̇ = E⁻¹·ω (PHYSICS_NOTES: Θ̇ = p + (q sinΘ + r cosΘ) tanH, Ḣ = q cosΘ − r sinΘ,
// Φ̇ = (q sinΘ + r cosΘ)/cosH). Singular at H = ±π/2 (gimbal lock).
inline Mat3 cardan_rate_matrix_inverse(const Vec3& alpha) {
  const double ct = std::cos(alpha(0)), st = std::sin(alpha(0));
  const double ch = std::cos(alpha(1)), th = std::tan(alpha(1));
  Mat3 m;
  m << 1.0, st * th, ct * th, 0.0, ct, -st, 0.0, st / ch, ct / ch;
  return m;
}

// α̇ = E(α)⁻¹·ω without forming the matrix.
inline Vec3 cardan_rates(const Vec3& alpha, const Vec3& omega) {
  const double ct = std::cos(alpha(0)), st = std::sin(alpha(0));
  const double ch = std::cos(alpha(1));
  const double a = omega(1) * st + omega(2) * ct;
  return {omega(0) + a * std::tan(alpha(1)), omega(1) * ct - omega(2) * st, a / ch};
}

// [v]×, the cross-product matrix: [v]×·w = v × w.
inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

}  // namespace ttlsim::dynamics
