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

// sin and cos of one angle.
struct SinCos {
  double s = 0.0, c = 1.0;
};

// Angles up to this size use the Taylor series below instead of the library (jitter angles are
// ~1e-9–1e-6 rad, so nearly every call of the 16 Hz path takes it).
inline constexpr double small_angle = 1e-3;

// cos a − 1 without cancellation: for |a| ≤ small_angle the series −(a²/2)(1 − (a²/12)(1 − a²/30)),
// relative truncation a⁶/20160 ≤ 5e-23; beyond it −2 sin²(a/2).
inline double cos_minus_1(double a) {
  if (std::abs(a) <= small_angle) {
    const double a2 = a * a;
    return -0.5 * a2 * (1.0 - a2 * (1.0 / 12.0) * (1.0 - a2 * (1.0 / 30.0)));
  }
  const double h = std::sin(0.5 * a);
  return -2.0 * h * h;
}

// sin a and cos a: for |a| ≤ small_angle the series a(1 − (a²/6)(1 − a²/20)) (relative truncation
// a⁶/5040 ≤ 2e-22) and 1 + cos_minus_1(a), both within rounding of the library values (test:
// tests/dynamics/test_kinematics.cpp) at a fraction of their cost; beyond it the library.
// Larger angles (the breathing half-angles ±φ_b/2, the same for every call of a step) go to the
// library through a two-entry per-thread memo of the last arguments: the same argument always
// gives the same bits, so the memo changes no result.
inline SinCos sin_cos(double a) {
  if (std::abs(a) <= small_angle) {
    const double a2 = a * a;
    return {a * (1.0 - a2 * (1.0 / 6.0) * (1.0 - a2 * (1.0 / 20.0))), 1.0 + cos_minus_1(a)};
  }
  struct Memo {
    double arg[2] = {0.0, 0.0};
    SinCos value[2];
    int next = 0;
  };
  thread_local Memo memo;
  for (int k = 0; k < 2; ++k)
    if (memo.arg[k] == a) return memo.value[k];
  const SinCos r{std::sin(a), std::cos(a)};
  memo.arg[memo.next] = a;
  memo.value[memo.next] = r;
  memo.next ^= 1;
  return r;
}

// sin and cos of a + b from those of a and b (angle addition).
inline SinCos sin_cos_sum(const SinCos& a, const SinCos& b) {
  return {a.s * b.c + a.c * b.s, a.c * b.c - a.s * b.s};
}

inline Mat3 rot_x(double a) {
  const auto [s, c] = sin_cos(a);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

inline Mat3 rot_y(double a) {
  const auto [s, c] = sin_cos(a);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

inline Mat3 rot_z(double a) {
  const auto [s, c] = sin_cos(a);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

// sin/cos of a from those of a nearby a0 (the same angle at the start of the integration step):
// sin(a0 + δ), cos(a0 + δ) with the Taylor series of sin δ, cos δ − 1 to δ⁵, δ⁴. For |δ| ≤ 1e-3 the
// truncation (δ⁶/720 ≤ 1.4e-21) is far below rounding; larger δ falls back to the library. Within a
// 1/16 s step the jitter angles move by ~1e-10 rad, so this replaces ~50 library calls per step.
inline SinCos sin_cos_near(double a, double a0, const SinCos& r0) {
  const double d = a - a0;
  if (d == 0.0) return r0;
  if (!(std::abs(d) <= 1e-3)) return sin_cos(a);
  const double d2 = d * d;
  const double sd = d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
  const double cm1 = -0.5 * d2 * (1.0 - d2 * (1.0 / 12.0));
  return {r0.s + (r0.s * cm1 + r0.c * sd), r0.c + (r0.c * cm1 - r0.s * sd)};
}

// T(α) = T_x(Θ)·T_y(H)·T_z(Φ) from the sines and cosines of (Θ, H, Φ), written out.
inline Mat3 cardan_matrix(const SinCos& t, const SinCos& h, const SinCos& p) {
  Mat3 m;
  m << h.c * p.c, h.c * p.s, -h.s,                                          //
      t.s * h.s * p.c - t.c * p.s, t.s * h.s * p.s + t.c * p.c, t.s * h.c,  //
      t.c * h.s * p.c + t.s * p.s, t.c * h.s * p.s - t.s * p.c, t.c * h.c;
  return m;
}

// α̇ = E(α)⁻¹·ω from the sines and cosines of (Θ, H).
inline Vec3 cardan_rates(const SinCos& t, const SinCos& h, const Vec3& omega) {
  const double a = omega(1) * t.s + omega(2) * t.c;
  return {omega(0) + a * h.s / h.c, omega(1) * t.c - omega(2) * t.s, a / h.c};
}

// T(α) = T_x(Θ)·T_y(H)·T_z(Φ), written out (reference-frame components → rotated-frame components).
inline Mat3 cardan_matrix(const Vec3& alpha) {
  return cardan_matrix(sin_cos(alpha(0)), sin_cos(alpha(1)), sin_cos(alpha(2)));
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

// E(α)⁻¹: α̇ = E⁻¹·ω (Θ̇ = p + (q sinΘ + r cosΘ) tanH, Ḣ = q cosΘ − r sinΘ,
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
  return cardan_rates(sin_cos(alpha(0)), sin_cos(alpha(1)), omega);
}

// [v]×, the cross-product matrix: [v]×·w = v × w.
inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

}  // namespace ttlsim::dynamics
