// Keplerian orbits (the LISA Orbits KeplerianOrbits model; docs/physics-model/orbits.md).
#include <gtest/gtest.h>

#include "orbit_checks.hpp"
#include "orbits/keplerian_orbits.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;
using constants::c;

namespace {
constexpr double year = constants::sidereal_year;
constexpr double day = 86400.0;
}  // namespace

TEST(Keplerian, ParametersMatchTheNotes) {
  const KeplerianOrbits o;
  EXPECT_NEAR(o.eccentricity(), 0.0048154, 5e-7);
  EXPECT_NEAR(o.inclination() * 180.0 / constants::pi, 0.478, 5e-4);
}

TEST(Keplerian, ArmsAnglesAndLttOverAYear) {
  const KeplerianOrbits o;
  const auto r = checks::measure(o, 0.0, year, 731, "keplerian");
  EXPECT_GT(r.arm.lo, 2.5e9 * (1 - 0.006));
  EXPECT_LT(r.arm.hi, 2.5e9 * (1 + 0.006));
  EXPECT_GT(r.angle_deg.lo, 60.0 - 0.3);
  EXPECT_LT(r.angle_deg.hi, 60.0 + 0.3);
  // τ ≈ L/c = 8.34 s, within the arm flexing.
  EXPECT_GT(r.ltt.lo, 8.339 * (1 - 0.006));
  EXPECT_LT(r.ltt.hi, 8.339 * (1 + 0.006));
}

TEST(Keplerian, OrbitalPeriodIsASiderealYear) {
  // Time of the return of spacecraft 1 to its initial position: root of (x(t) − x(0))·v(0) near a year.
  const KeplerianOrbits o;
  const Vec3 x0 = o.position(1, 0.0), v0 = o.velocity(1, 0.0);
  auto f = [&](double t) { return (o.position(1, t) - x0).dot(v0); };
  double lo = year - 5 * day, hi = year + 5 * day;
  ASSERT_LT(f(lo), 0.0);
  ASSERT_GT(f(hi), 0.0);
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  const double period = 0.5 * (lo + hi);
  std::cout << "measured period " << period / day << " d, sidereal year " << year / day << " d\n";
  EXPECT_LT(std::abs(period / year - 1.0), 1e-4);
}

TEST(Keplerian, DerivativesAndNewtonianAcceleration) {
  const KeplerianOrbits o;
  const double h = 100.0;
  for (int sc = 1; sc <= 3; ++sc)
    for (double t : {0.0, 0.31 * year, 0.77 * year}) {
      const State s = o.state(sc, t);
      // The exact Kepler ellipse: a = −GM x / |x|³.
      const Vec3 newton = -constants::gm_sun * s.x / std::pow(s.x.norm(), 3);
      EXPECT_LT((s.a - newton).norm(), 1e-9 * newton.norm());
      const Vec3 vnum = (o.position(sc, t + h) - o.position(sc, t - h)) / (2 * h);
      const Vec3 anum = (o.velocity(sc, t + h) - o.velocity(sc, t - h)) / (2 * h);
      EXPECT_LT((s.v - vnum).norm(), 1e-8 * s.v.norm());
      EXPECT_LT((s.a - anum).norm(), 1e-6 * s.a.norm());
    }
}

TEST(Keplerian, LttSolvesTheLightCone) {
  // Independent solver: bisection of c·τ − |x_i(t) − x_j(t − τ)| on [8 s, 9 s].
  const KeplerianOrbits o;
  for (Mosa m : all_mosas) {
    const double t = 0.4 * year;
    auto g = [&](double tau) {
      return c * tau - (o.position(sc_of(m), t) - o.position(remote_sc_of(m), t - tau)).norm();
    };
    double lo = 8.0, hi = 9.0;
    for (int it = 0; it < 70; ++it) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) < 0.0 ? lo : hi) = mid;
    }
    // Both evaluate |x_i − x_j| of heliocentric positions rounded to ulp(1 au) ≈ 3e-5 m ≈ 1e-13 s.
    EXPECT_NEAR(o.ltt(m, t), 0.5 * (lo + hi), 5e-13) << "link " << name(m);
  }
}

TEST(Keplerian, LttRateIsTheDerivativeOfLtt) {
  for (bool shapiro : {false, true}) {
    KeplerianParameters p;
    p.shapiro = shapiro;
    const KeplerianOrbits o(p);
    const double h = 50.0;
    double worst = 0.0, biggest = 0.0;
    for (int k = 0; k < 60; ++k) {
      const double t = year * k / 59.0;
      for (Mosa m : all_mosas) {
        const double num = (o.ltt(m, t + h) - o.ltt(m, t - h)) / (2 * h);
        const double rate = o.ltt_rate(m, t);
        EXPECT_NEAR(rate, num, 1e-12) << "link " << name(m) << ", t = " << t << ", shapiro " << shapiro;
        worst = std::max(worst, std::abs(rate - num));
        biggest = std::max(biggest, std::abs(rate));
      }
    }
    std::cout << "shapiro " << shapiro << ": max |dtau/dt| = " << biggest
              << ", max |analytic - numerical| = " << worst << "\n";
    EXPECT_GT(biggest, 1e-9);  // the rate is not trivially zero
  }
}

TEST(Keplerian, ShapiroDelayMagnitude) {
  KeplerianParameters p;
  p.shapiro = true;
  const KeplerianOrbits with(p), without;
  const double t = 0.2 * year;
  for (Mosa m : all_mosas) {
    const double d = with.ltt(m, t) - without.ltt(m, t);
    // (R_s/c) ln((r_e + r_r + L)/(r_e + r_r − L)) ≈ R_s L / (c r̄), r̄ = (r_e + r_r)/2, to (L/2r̄)²/3.
    const double r = 0.5 * (with.position(sc_of(m), t).norm() + with.position(remote_sc_of(m), t).norm());
    const double L = (with.position(sc_of(m), t) - with.position(remote_sc_of(m), t)).norm();
    EXPECT_NEAR(d, constants::sun_schwarzschild * L / (c * r), 1e-3 * d) << "link " << name(m);
  }
}

TEST(Keplerian, LttAsymmetryFollowsTheConstellationVelocity) {
  checks::expect_ltt_asymmetry(KeplerianOrbits(), 0.0, year, 25);
}

TEST(Keplerian, PointingAndFrameRates) {
  const KeplerianOrbits o;
  for (double t : {0.0, 0.13 * year, 0.5 * year, 0.91 * year}) {
    checks::expect_pointing_along_arms(o, t);
    checks::expect_frame_rates(o, t, 1000.0);
    // ω_O/J: orbital rate about the ecliptic pole plus the cartwheel rotation about the normal
    // n̂ (−1 turn a year): ω ≈ Ω(ẑ − n̂) with |ẑ − n̂| = 2 sin 30° = 1, so |ω| ≈ Ω.
    const double Omega = 2 * constants::pi / year;
    for (int i = 1; i <= 3; ++i) {
      const Vec3 w = o.omega_OJ(i, t);
      const Vec3 normal = o.frame_O(i, t).row(2).transpose();
      const Vec3 expected = Omega * (Vec3::UnitZ() - (normal.z() > 0 ? normal : Vec3(-normal)));
      EXPECT_NEAR(w.norm(), Omega, 0.02 * Omega) << "sc " << i;
      EXPECT_LT((w - expected).norm(), 0.03 * Omega) << "sc " << i;
      // ω̇ = −Ω dn̂/dt, and n̂ precesses at Ω on a 60° cone: |ω̇| ≈ Ω² sin 60°.
      EXPECT_NEAR(o.omega_dot_OJ(i, t).norm(), Omega * Omega * std::sqrt(3.0) / 2, 0.03 * Omega * Omega);
    }
  }
}

TEST(Keplerian, GridEvaluationEqualsScalarCalls) {
  const KeplerianOrbits o;
  const TimeGrid g{1000.0, 0.0625, 16 * 1800};  // half an hour at 16 Hz: the iteration converges everywhere
  const LinkSeries s = o.link_series(g);
  for (Mosa m : all_mosas)
    for (std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{7777}, g.size - 1}) {
      // Warm and cold starts end on iterates that agree to the positions' rounding (~1e-13 s).
      EXPECT_NEAR(s.ltt[m][k], o.ltt(m, g.time(k)), 5e-13);
      EXPECT_NEAR(s.ltt_rate[m][k], o.ltt_rate(m, g.time(k)), 1e-18);
    }
  const auto phi = o.breathing_angles(g);
  EXPECT_NEAR(phi.sc(2)[500], o.breathing_angle(2, g.time(500)), 1e-15);
}
