// App. C bias prediction: the K formulas for white series (ρ = 0, simple ratios derived by hand),
// the auto-correlation estimator against closed forms (sinusoid sums at fractional lags, AR(1) at
// integer lags), K from coloured series against K from their exact ρ, and the bias equations.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/error.hpp"
#include "core/noise_stream.hpp"
#include "inference/bias.hpp"
#include "inference/diagnostics.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using test::fs;

AcStats white(double var) { return AcStats{var, 0, 0, 0, 0}; }

// With ρ = 0: AC1 = 3σ², AC2 = 13σ², AC3 = 3σ², AC4 = 7σ². All variances equal:
// K_η1 = 3/(12+12+6), K_η2 = 3/(12+12+18), K_η3 = 13/(52+52+14+36), K_η4 = 13/(52+52+12+42),
// K_φ1 = 3/(12+12), K_φ2 = 3/(12+12+24), K_φ3 = 13/(52+52+48), K_φ4 = 13/(52+52+56).
TEST(BiasK, WhiteSeriesReduceToRatios) {
  JitterStats j{white(1), white(1), white(1), white(1), white(1), white(1), white(1)};
  const BiasK k = bias_k(j);
  EXPECT_DOUBLE_EQ(k.eta[0], 3.0 / 30);
  EXPECT_DOUBLE_EQ(k.eta[1], 3.0 / 42);
  EXPECT_DOUBLE_EQ(k.eta[2], 13.0 / 154);
  EXPECT_DOUBLE_EQ(k.eta[3], 13.0 / 158);
  EXPECT_DOUBLE_EQ(k.phi[0], 3.0 / 24);
  EXPECT_DOUBLE_EQ(k.phi[1], 3.0 / 48);
  EXPECT_DOUBLE_EQ(k.phi[2], 13.0 / 152);
  EXPECT_DOUBLE_EQ(k.phi[3], 13.0 / 160);
  // MOSA φ far below the readout noise and no spacecraft Φ: K_φ1 → +1/4 (the paper
  // prints −0.25: docs/physics-model.md, "Paper errata"); no noise: every K = 0.
  JitterStats q = j;
  q.phi = white(1e-12);
  q.phi_sc = white(0);
  EXPECT_NEAR(bias_k(q).phi[0], 0.25, 1e-12);
  JitterStats z = j;
  z.n_eta = z.n_phi = white(0);
  for (double v : bias_k(z).eta) EXPECT_EQ(v, 0.0);
  for (double v : bias_k(z).phi) EXPECT_EQ(v, 0.0);
}

TEST(Autocorrelation, WhiteNoise) {
  const std::size_t n = 200000;
  NoiseStream s(NoiseKey{3, 4}, "test/bias/white");
  std::vector<double> x(n);
  s.gaussian(x);
  for (double& v : x) v = 2.0 * v + 0.5;  // σ² = 4, mean removed by the estimator
  const AcStats a = autocorrelation_stats(x, 8.3, fs);
  const double tol = 5 / std::sqrt(double(n));
  EXPECT_NEAR(a.var, 4.0, 4.0 * 5 * std::sqrt(2.0 / n));
  for (double r : {a.rho2, a.rho4, a.rho6, a.rho8}) EXPECT_NEAR(r, 0.0, tol);
}

// x = Σ a_i cos(ω_i t + φ_i): ρ(L) = Σ a_i² cos(ω_i L)/Σ a_i², at the fractional lags 2kτ·fs.
struct Sines {
  std::vector<double> a, f, ph;
  std::vector<double> series(std::size_t n) const {
    std::vector<double> x(n, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t k = 0; k < n; ++k)
        x[k] += a[i] * std::cos(2 * std::numbers::pi * f[i] * double(k) / fs + ph[i]);
    return x;
  }
  AcStats exact(double tau) const {
    double s2 = 0;
    for (double v : a) s2 += v * v;
    auto rho = [&](double lag) {
      double r = 0;
      for (std::size_t i = 0; i < a.size(); ++i)
        r += a[i] * a[i] * std::cos(2 * std::numbers::pi * f[i] * lag);
      return r / s2;
    };
    return {s2 / 2, rho(2 * tau), rho(4 * tau), rho(6 * tau), rho(8 * tau)};
  }
};

TEST(Autocorrelation, SinusoidSumsAtFractionalLags) {
  const Sines s{{1.0, 0.7, 0.4}, {0.0213, 0.0377, 0.0581}, {0.1, 1.2, 2.3}};
  const double tau = 8.337;  // 2τ·fs = 66.696 samples: a fractional lag
  const AcStats e = s.exact(tau), a = autocorrelation_stats(s.series(400000), tau, fs);
  std::cout << "rho2: measured " << a.rho2 << ", exact " << e.rho2 << "; rho8: " << a.rho8 << " vs " << e.rho8
            << "\n";
  EXPECT_NEAR(a.var, e.var, 1e-3 * e.var);
  EXPECT_NEAR(a.rho2, e.rho2, 2e-3);
  EXPECT_NEAR(a.rho4, e.rho4, 2e-3);
  EXPECT_NEAR(a.rho6, e.rho6, 2e-3);
  EXPECT_NEAR(a.rho8, e.rho8, 2e-3);
}

TEST(Autocorrelation, Ar1AtIntegerLags) {
  // x_k = a x_{k−1} + e_k: ρ(L) = a^L; τ = 8.25 s makes 2τ·fs = 66 samples.
  const std::size_t n = 1000000;
  const double phi = 0.98;
  NoiseStream s(NoiseKey{5, 6}, "test/bias/ar1");
  std::vector<double> x(n);
  double v = 0;
  for (double& y : x) y = v = phi * v + s.gaussian();
  const AcStats a = autocorrelation_stats(x, 8.25, fs);
  EXPECT_NEAR(a.var, 1 / (1 - phi * phi), 0.03 / (1 - phi * phi));
  EXPECT_NEAR(a.rho2, std::pow(phi, 66), 0.02);
  EXPECT_NEAR(a.rho4, std::pow(phi, 132), 0.02);
  EXPECT_NEAR(a.rho8, std::pow(phi, 264), 0.02);
}

// K from coloured series (statistics measured, pooled over spacecraft/MOSAs) against K from the
// exact variances and auto-correlations.
TEST(BiasK, ColouredSeriesAgainstExactAutocorrelations) {
  const double tau = 8.337;
  const std::size_t n = 200000;
  const Sines sc{{1.0, 0.5}, {0.025, 0.041}, {0.3, 0.9}}, mo{{0.3, 0.2}, {0.019, 0.061}, {1.1, 0.2}},
      no{{0.6, 0.6, 0.6}, {0.033, 0.047, 0.067}, {0.5, 2.0, 2.9}};
  JitterStats exact{sc.exact(tau), sc.exact(tau), sc.exact(tau), mo.exact(tau),
                    mo.exact(tau), no.exact(tau), no.exact(tau)};
  const std::vector<double> xs = sc.series(n), xm = mo.series(n), xn = no.series(n);
  const AcStats ms = autocorrelation_stats(xs, tau, fs), mm = autocorrelation_stats(xm, tau, fs),
                mn = autocorrelation_stats(xn, tau, fs);
  const std::vector<AcStats> three(3, ms), six_m(6, mm), six_n(6, mn);
  JitterStats measured{pooled(three), pooled(three), pooled(three), pooled(six_m),
                       pooled(six_m), pooled(six_n), pooled(six_n)};
  const BiasK ke = bias_k(exact), km = bias_k(measured);
  for (int i = 0; i < 4; ++i) {
    std::cout << "K_eta" << i + 1 << " " << km.eta[i] << " (exact " << ke.eta[i] << "), K_phi" << i + 1 << " "
              << km.phi[i] << " (exact " << ke.phi[i] << ")\n";
    EXPECT_NEAR(km.eta[i], ke.eta[i], 1e-2 * std::abs(ke.eta[i]));
    EXPECT_NEAR(km.phi[i], ke.phi[i], 1e-2 * std::abs(ke.phi[i]));
  }
  // Pooling: σ² is the mean, ρ the variance-weighted mean.
  const std::vector<AcStats> mix = {AcStats{1, 0.5, 0, 0, 0}, AcStats{3, -0.5, 0, 0, 0}};
  EXPECT_DOUBLE_EQ(pooled(mix).var, 2.0);
  EXPECT_DOUBLE_EQ(pooled(mix).rho2, -0.25);
}

// Eqs. bias-general-rx/tx (overall sign reversed, see bias.hpp): one unit Rx12η coefficient, and
// equal coefficients (only K3 survives: −4K_α3·C, whose RMS is √(8(K_η3² + K_φ3²))|C|).
TEST(BiasPrediction, Equations) {
  BiasK k;
  k.eta = {0.01, 0.02, 0.03, 0.04};
  k.phi = {-0.1, 0.2, 0.3, -0.4};
  Coefficients c{};
  c[coeff_index("Rx12eta")] = 1.0;
  const Coefficients b = predicted_bias(k, c);
  EXPECT_DOUBLE_EQ(b[coeff_index("Rx12eta")], -(0.01 + 0.02 + 0.03 + 0.04));
  EXPECT_DOUBLE_EQ(b[coeff_index("Rx13eta")], -(0.01 - 0.02 + 0.03 - 0.04));
  EXPECT_DOUBLE_EQ(b[coeff_index("Tx12eta")], -(-0.01 - 0.02 + 0.03 + 0.04));
  EXPECT_DOUBLE_EQ(b[coeff_index("Tx13eta")], -(-0.01 + 0.02 + 0.03 - 0.04));
  for (const char* other : {"Rx23eta", "Rx21eta", "Tx31eta", "Rx12phi", "Tx13phi"})
    EXPECT_EQ(b[coeff_index(other)], 0.0) << other;
  const double level = 23e-3;
  const Coefficients be = predicted_bias(k, equal_coefficients(level));
  for (std::size_t q = 0; q < n_coeff; ++q)
    EXPECT_NEAR(be[q], -4 * (coeff_id(q).angle == Angle::eta ? k.eta[2] : k.phi[2]) * level, 1e-15);
  EXPECT_NEAR(rms(be), equal_bias_rms(k, level), 1e-15);
  EXPECT_NEAR(equal_bias_rms(k, level), std::sqrt(8 * (0.03 * 0.03 + 0.3 * 0.3)) * level, 1e-15);
}

TEST(Autocorrelation, TooShortIsInputError) {
  std::vector<double> x(300, 1.0);
  EXPECT_THROW(autocorrelation_stats(x, 8.3, fs), InputError);
  EXPECT_THROW(autocorrelation_stats(std::vector<double>(10000, 1.0), -1.0, fs), InputError);
}

}  // namespace
}  // namespace ttlsim::inference
