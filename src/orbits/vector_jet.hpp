#pragma once
// Second-order jets (value, first and second time derivative) of 3-vectors, so the orbital frame
// O and its rotation rate follow analytically from positions, velocities and accelerations.
#include <cmath>

#include "orbits/orbits.hpp"

namespace ttlsim::orbits {

struct VecJet {
  Vec3 v = Vec3::Zero(), d = Vec3::Zero(), dd = Vec3::Zero();
};

inline VecJet jet_of(const State& s) { return {s.x, s.v, s.a}; }

inline VecJet operator-(const VecJet& a, const VecJet& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline VecJet operator+(const VecJet& a, const VecJet& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }

// (a × b)^(k) by the Leibniz rule.
inline VecJet cross(const VecJet& a, const VecJet& b) {
  return {a.v.cross(b.v), a.d.cross(b.v) + a.v.cross(b.d),
          a.dd.cross(b.v) + 2.0 * a.d.cross(b.d) + a.v.cross(b.dd)};
}

// w/|w| with its derivatives: s = w·w, r = s^(−1/2), u = r·w.
inline VecJet normalized(const VecJet& w) {
  const double s = w.v.squaredNorm();
  const double sd = 2.0 * w.v.dot(w.d);
  const double sdd = 2.0 * (w.d.squaredNorm() + w.v.dot(w.dd));
  const double r = 1.0 / std::sqrt(s);
  const double r1 = -0.5 * r / s;   // dr/ds
  const double r2 = -1.5 * r1 / s;  // d²r/ds²
  const double rd = r1 * sd;
  const double rdd = r2 * sd * sd + r1 * sdd;
  return {r * w.v, rd * w.v + r * w.d, rdd * w.v + 2.0 * rd * w.d + r * w.dd};
}

}  // namespace ttlsim::orbits
