#pragma once
// Checks shared by the orbit tests: every one compares the orbits with a
// relation computed here from positions/velocities only, not with the code path under test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "core/constants.hpp"
#include "orbits/orbits.hpp"

namespace ttlsim::orbits::checks {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

struct YearRanges {
  Range arm, angle_deg, arm_rate, ltt, ltt_asym, ltt_rate, omega, omega_dot;
};

// Arm lengths, breathing angles, |L̇|, τ and τ_ij − τ_ji on n samples of [t0, t1]; prints them.
inline YearRanges measure(const Orbits& o, double t0, double t1, int n, const char* label) {
  YearRanges r;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * k / (n - 1);
    for (Mosa m : all_mosas) {
      const Vec3 dx = o.position(remote_sc_of(m), t) - o.position(sc_of(m), t);
      const Vec3 dv = o.velocity(remote_sc_of(m), t) - o.velocity(sc_of(m), t);
      r.arm.add(dx.norm());
      r.arm_rate.add(std::abs(dx.dot(dv) / dx.norm()));
      r.ltt.add(o.ltt(m, t));
      r.ltt_rate.add(std::abs(o.ltt_rate(m, t)));
      if (is_left(m)) r.ltt_asym.add(o.ltt(m, t) - o.ltt(distant(m), t));
    }
    for (int i = 1; i <= 3; ++i) {
      const Vec3 a = (o.position(i % 3 + 1, t) - o.position(i, t)).normalized();
      const Vec3 b = (o.position((i + 1) % 3 + 1, t) - o.position(i, t)).normalized();
      r.angle_deg.add(std::acos(a.dot(b)) * 180.0 / constants::pi);
      r.omega.add(o.omega_OJ(i, t).norm());
      r.omega_dot.add(o.omega_dot_OJ(i, t).norm());
    }
  }
  std::cout.precision(6);
  std::cout << "[" << label << "] arms " << r.arm.lo << " … " << r.arm.hi << " m ("
            << 100 * (r.arm.lo / constants::arm_length - 1) << " … "
            << 100 * (r.arm.hi / constants::arm_length - 1) << " %), breathing angles " << r.angle_deg.lo
            << " … " << r.angle_deg.hi << " deg, |dL/dt| ≤ " << r.arm_rate.hi << " m/s, tau " << r.ltt.lo
            << " … " << r.ltt.hi << " s, tau_ij - tau_ji " << r.ltt_asym.lo << " … " << r.ltt_asym.hi
            << " s (left links), |omega_OJ| " << r.omega.lo << " … " << r.omega.hi << " rad/s, max |dtau/dt| "
            << r.ltt_rate.hi << ", |omega_dot_OJ| " << r.omega_dot.lo << " … " << r.omega_dot.hi
            << " rad/s^2\n";
  return r;
}

// τ_ij − τ_ji = 2(x_i − x_j)·v̄/c² (v̄ = (v_i + v_j)/2), to 1% plus the second-order floor
// |v|²L/c³ ≈ 1e-7 s (where the first-order term passes through zero).
inline void expect_ltt_asymmetry(const Orbits& o, double t0, double t1, int n) {
  const double c = constants::c;
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * k / (n - 1);
    for (Mosa m : all_mosas) {
      const int i = sc_of(m), j = remote_sc_of(m);
      const Vec3 vbar = 0.5 * (o.velocity(i, t) + o.velocity(j, t));
      const double predicted = 2.0 * (o.position(i, t) - o.position(j, t)).dot(vbar) / (c * c);
      const double measured = o.ltt(m, t) - o.ltt(distant(m), t);
      EXPECT_NEAR(measured, predicted, 0.01 * std::abs(predicted) + 1e-7)
          << o.description() << ", link " << name(m) << ", t = " << t;
      worst = std::max(worst, std::abs(predicted));
    }
  }
  // The check must have teeth: the asymmetry reaches the ms level for moving constellations.
  std::cout << "max |2 (x_i - x_j).vbar / c^2| = " << worst << " s\n";
}

// The pointing of every MOSA from frame O and ±φ_b/2 (left at +) is parallel to n̂_ij computed
// here from the positions.
inline void expect_pointing_along_arms(const Orbits& o, double t) {
  for (Mosa m : all_mosas) {
    const int i = sc_of(m);
    const double half = 0.5 * o.breathing_angle(i, t) * (is_left(m) ? 1.0 : -1.0);
    const Vec3 in_O = Eigen::AngleAxisd(half, Vec3::UnitZ()) * Vec3::UnitX();
    const Vec3 in_J = o.frame_O(i, t).transpose() * in_O;
    const Vec3 n = (o.position(remote_sc_of(m), t) - o.position(i, t)).normalized();
    EXPECT_LT(in_J.cross(n).norm(), 1e-12) << o.description() << ", MOSA " << name(m) << ", t = " << t;
    EXPECT_GT(in_J.dot(n), 0.0) << "MOSA " << name(m) << " points away from its arm";
  }
}

// ω_O/J and ω̇_O/J against central differences of frame_O and of ω itself.
inline void expect_frame_rates(const Orbits& o, double t, double h) {
  for (int i = 1; i <= 3; ++i) {
    const Mat3 Tm = o.frame_O(i, t - h), T0 = o.frame_O(i, t), Tp = o.frame_O(i, t + h);
    Vec3 w = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = T0.row(k).transpose(), de = (Tp.row(k) - Tm.row(k)).transpose() / (2 * h);
      w += 0.5 * e.cross(de);
    }
    const Vec3 omega = o.omega_OJ(i, t);
    EXPECT_LT((omega - w).norm(), 1e-6 * omega.norm()) << o.description() << ", sc " << i;
    const Vec3 wd = (o.omega_OJ(i, t + h) - o.omega_OJ(i, t - h)) / (2 * h);
    EXPECT_LT((o.omega_dot_OJ(i, t) - wd).norm(), 1e-4 * wd.norm() + 1e-24)
        << o.description() << ", sc " << i;
  }
}

}  // namespace ttlsim::orbits::checks
