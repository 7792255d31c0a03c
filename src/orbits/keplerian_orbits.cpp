#include "orbits/keplerian_orbits.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace ttlsim::orbits {

KeplerianOrbits::KeplerianOrbits(const KeplerianParameters& p) : GeometricLtt(p.shapiro), p_(p) {
  if (!(p.arm_length > 0.0) || !(p.semi_major_axis > 10.0 * p.arm_length))
    throw InputError("Keplerian orbits: need 0 < arm_length < semi_major_axis / 10, got arm_length = " +
                     std::to_string(p.arm_length) +
                     " m, semi_major_axis = " + std::to_string(p.semi_major_axis) + " m");
  // LISA Orbits KeplerianOrbits: α = L/(2a), ν = π/3 + 5α/8, e = √(1 + 4α cos ν/√3 + 4α²/3) − 1,
  // tan i = α sin ν / (√3/2 + α cos ν).
  const double alpha = p.arm_length / (2.0 * p.semi_major_axis);
  const double nu = constants::pi / 3.0 + 5.0 * alpha / 8.0;
  e_ = std::sqrt(1.0 + 4.0 * alpha * std::cos(nu) / std::sqrt(3.0) + 4.0 * alpha * alpha / 3.0) - 1.0;
  inc_ = std::atan(alpha * std::sin(nu) / (std::sqrt(3.0) / 2.0 + alpha * std::cos(nu)));
  n_ = std::sqrt(constants::gm_sun / (p.semi_major_axis * p.semi_major_axis * p.semi_major_axis));
  cos_i_ = std::cos(inc_);
  sin_i_ = std::sin(inc_);
  sqrt_1me2_ = std::sqrt(1.0 - e_ * e_);
  for (int k = 1; k <= 3; ++k) {
    theta_.sc(k) = 2.0 * constants::pi * (k - 1) / 3.0;
    cos_lambda_.sc(k) = std::cos(p.lambda1 + theta_.sc(k));
    sin_lambda_.sc(k) = std::sin(p.lambda1 + theta_.sc(k));
  }
}

double KeplerianOrbits::t_begin() const { return -std::numeric_limits<double>::infinity(); }
double KeplerianOrbits::t_end() const { return std::numeric_limits<double>::infinity(); }

std::string KeplerianOrbits::description() const {
  std::ostringstream os;
  os << "Keplerian orbits (L = " << p_.arm_length << " m, a = " << p_.semi_major_axis << " m)";
  return os.str();
}

State KeplerianOrbits::state(int sc, double t) const {
  if (sc < 1 || sc > 3)
    throw Error("Keplerian orbits: spacecraft index " + std::to_string(sc) + " not in 1..3");
  check_time(t, "spacecraft state");
  return kepler_state(sc, t);
}

State KeplerianOrbits::kepler_state(int sc, double t) const {
  // Mean anomaly m_k = m_1 − θ_k + n(t − t_init), reduced to [−π, π] before solving.
  const double M = std::remainder(p_.m1 - theta_.sc(sc) + n_ * (t - p_.t_init), 2.0 * constants::pi);
  // Kepler's equation ψ − e sin ψ = M by Newton (quadratic convergence; e ≈ 0.005 needs 2–3 steps).
  double psi = M + e_ * std::sin(M);
  for (int it = 0; it < 20; ++it) {
    const double step = (psi - e_ * std::sin(psi) - M) / (1.0 - e_ * std::cos(psi));
    psi -= step;
    if (std::abs(step) <= 1e-15) break;
  }
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double a = p_.semi_major_axis;
  const double psi_d = n_ / (1.0 - e_ * cp);                    // ψ̇
  const double psi_dd = -e_ * sp * psi_d * psi_d * psi_d / n_;  // ψ̈ = −e sin ψ ψ̇³ / n
  // Reference orbit x = a cos i (cos ψ − e), y = a √(1−e²) sin ψ, z = −a sin i (cos ψ − e).
  const Vec3 r(a * cos_i_ * (cp - e_), a * sqrt_1me2_ * sp, -a * sin_i_ * (cp - e_));
  const Vec3 dr_dpsi(-a * cos_i_ * sp, a * sqrt_1me2_ * cp, a * sin_i_ * sp);
  const Vec3 d2r_dpsi2(-a * cos_i_ * cp, -a * sqrt_1me2_ * sp, a * sin_i_ * cp);
  const Vec3 v = dr_dpsi * psi_d;
  const Vec3 acc = d2r_dpsi2 * (psi_d * psi_d) + dr_dpsi * psi_dd;
  // Rotation about z by λ_k = λ_1 + θ_k.
  const double cl = cos_lambda_.sc(sc), sl = sin_lambda_.sc(sc);
  auto rot = [cl, sl](const Vec3& u) {
    return Vec3(cl * u.x() - sl * u.y(), sl * u.x() + cl * u.y(), u.z());
  };
  return {rot(r), rot(v), rot(acc)};
}

}  // namespace ttlsim::orbits
