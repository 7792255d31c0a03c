// Interpolants of sampled orbits reproduce polynomials of their degree exactly (with derivatives).
#include <gtest/gtest.h>

#include <cmath>

#include "orbits/piecewise_poly.hpp"

using ttlsim::orbits::PiecewisePoly;

namespace {
// p(t) = Σ c_k t^k and its derivatives.
struct Poly {
  std::vector<double> c;
  double operator()(double t, int der = 0) const {
    double s = 0.0;
    for (std::size_t k = static_cast<std::size_t>(der); k < c.size(); ++k) {
      double f = 1.0;
      for (int d = 0; d < der; ++d) f *= static_cast<double>(k - static_cast<std::size_t>(d));
      s += f * c[k] * std::pow(t, static_cast<double>(k - static_cast<std::size_t>(der)));
    }
    return s;
  }
};

std::vector<double> nonuniform(std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = 0.9 * k + 0.15 * std::sin(1.7 * k);
  return t;
}
}  // namespace

TEST(PiecewisePoly, QuinticHermiteIsExactForQuintics) {
  const Poly p{{0.3, -1.1, 0.7, 0.2, -0.05, 0.01}};
  const auto t = nonuniform(7);
  std::vector<double> y, dy, d2y;
  for (double tk : t) {
    y.push_back(p(tk));
    dy.push_back(p(tk, 1));
    d2y.push_back(p(tk, 2));
  }
  const auto pp = PiecewisePoly::hermite5(t, y, dy, d2y, 1);
  for (double tt = 0.0; tt < 5.0; tt += 0.173) {
    double v, d1, d2;
    pp.eval(tt, 0, 1, &v, &d1, &d2);
    EXPECT_NEAR(v, p(tt), 1e-12);
    EXPECT_NEAR(d1, p(tt, 1), 1e-11);
    EXPECT_NEAR(d2, p(tt, 2), 1e-10);
  }
}

TEST(PiecewisePoly, CubicHermiteIsExactForCubics) {
  const Poly p{{2.0, 0.5, -0.3, 0.04}};
  const auto t = nonuniform(6);
  std::vector<double> y, dy;
  for (double tk : t) {
    y.push_back(p(tk));
    dy.push_back(p(tk, 1));
  }
  const auto pp = PiecewisePoly::hermite3(t, y, dy, 1);
  for (double tt = 0.0; tt < 4.3; tt += 0.119) {
    double v, d1;
    pp.eval(tt, 0, 1, &v, &d1);
    EXPECT_NEAR(v, p(tt), 1e-12);
    EXPECT_NEAR(d1, p(tt, 1), 1e-11);
  }
}

TEST(PiecewisePoly, LagrangeIsExactForItsDegreeWithTwoComponents) {
  const Poly p{{1.0, -0.4, 0.3, 0.02, -0.01, 0.003, -0.0004, 0.00002}};  // degree 7
  const Poly q{{-2.0, 0.1, 0.05}};
  const auto t = nonuniform(14);
  std::vector<double> y;
  for (double tk : t) {
    y.push_back(p(tk));
    y.push_back(q(tk));
  }
  const auto pp = PiecewisePoly::lagrange(t, y, 2, 8);
  for (double tt = -0.2; tt < 11.9; tt += 0.0917) {  // includes a little extrapolation at the start
    double v[2], d1[2], d2[2];
    pp.eval(tt, 0, 2, v, d1, d2);
    EXPECT_NEAR(v[0], p(tt), 1e-9 * (1 + std::abs(p(tt))));
    EXPECT_NEAR(d1[0], p(tt, 1), 1e-8 * (1 + std::abs(p(tt, 1))));
    EXPECT_NEAR(d2[0], p(tt, 2), 1e-7 * (1 + std::abs(p(tt, 2))));
    EXPECT_NEAR(v[1], q(tt), 1e-12);
    EXPECT_NEAR(d1[1], q(tt, 1), 1e-11);
  }
}

// The piece search starts from a uniform-spacing guess: on a strongly non-uniform grid (spacings
// growing 1.5× per sample) every value must still come from the piece holding t (the last t_k ≤ t,
// clamped to the first/last piece outside), checked against cubic Hermite pieces evaluated here
// from data that is no global polynomial, at the samples, just below them, between them and
// outside. Leaving out derivatives must not change the value or the first derivative (bits).
TEST(PiecewisePoly, FindsThePieceOnNonUniformGridsAndDerivativesAreIndependent) {
  std::vector<double> t, y, dy;
  for (int k = 0; k < 25; ++k) {
    t.push_back(0.01 * (std::pow(1.5, k) - 1.0));
    y.push_back(std::sin(3.7 * k));
    dy.push_back(std::cos(1.3 * k));
  }
  const auto pp = PiecewisePoly::hermite3(t, y, dy, 1);
  std::vector<double> probes = {t.front() - 1.0, t.back() + 5.0};
  for (std::size_t k = 0; k < t.size(); ++k) {
    probes.push_back(t[k]);
    probes.push_back(std::nextafter(t[k], -1e300));
    if (k + 1 < t.size()) probes.push_back(0.3 * t[k] + 0.7 * t[k + 1]);
  }
  for (double tt : probes) {
    std::size_t k = 0;
    while (k + 2 < t.size() && t[k + 1] <= tt) ++k;
    const double h = t[k + 1] - t[k], s = (tt - t[k]) / h;
    const double want = (2 * s * s * s - 3 * s * s + 1) * y[k] + (s * s * s - 2 * s * s + s) * h * dy[k] +
                        (-2 * s * s * s + 3 * s * s) * y[k + 1] + (s * s * s - s * s) * h * dy[k + 1];
    double v0, v1, d1, v2, d1b, d2;
    pp.eval(tt, 0, 1, &v0);
    pp.eval(tt, 0, 1, &v1, &d1);
    pp.eval(tt, 0, 1, &v2, &d1b, &d2);
    EXPECT_NEAR(v0, want, 1e-9 * (1.0 + std::abs(want))) << "t = " << tt;
    EXPECT_EQ(v0, v1);
    EXPECT_EQ(v0, v2);
    EXPECT_EQ(d1, d1b);
  }
}
