// Laser frequency noise cancels in second-generation X with time-varying (linear) delays, and
// the check has teeth: without Doppler factors, or with τ_ij and τ_ji swapped, it fails.
//
// Six independent lasers p_ij (one per MOSA) are analytic sums of sinusoids, so the beatnotes
// of the notes' model are exact (no interpolation in the test data):
//   ISI_ij(t) = (1 − τ̇_ij)·p_ji(t − τ_ij(t)) − p_ij(t),  RFI_ij = TMI_ij = p_ik(t) − p_ij(t).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <vector>

#include "tdi/michelson.hpp"

namespace ttlsim::tdi {
namespace {

constexpr double scenario_fs = 4.0;
constexpr std::size_t scenario_samples = 80000;  // 20 000 s

struct Laser {
  std::vector<double> amp, freq, phase;
  double operator()(double t) const {
    double v = 0.0;
    for (std::size_t q = 0; q < amp.size(); ++q)
      v += amp[q] * std::sin(2 * std::numbers::pi * freq[q] * t + phase[q]);
    return v;
  }
};

struct Scenario {
  Delays delays;
  Beatnotes beatnotes;
  double isi_rms = 0.0;
};

// 30 Hz/√Hz-like lasers: 120 tones log-spaced over 0.1 mHz … 0.4 Hz with power ∝ bandwidth.
Scenario make_setup() {
  PerMosa<double> tau0, rate;
  const double t0[] = {8.301, 8.45, 8.1917, 8.3023, 8.4488, 8.1931};  // paper order 12,13,23,21,31,32
  const double r0[] = {1.2e-8, -0.8e-8, 2.0e-8, 1.1e-8, -0.9e-8, 1.9e-8};
  for (std::size_t k = 0; k < n_mosa; ++k) {
    tau0[k] = t0[k];
    rate[k] = r0[k];
  }
  std::mt19937_64 gen(2024);
  std::uniform_real_distribution<double> u(0.0, 2 * std::numbers::pi);
  const std::size_t tones = 120;
  const double fmin = 1e-4, fmax = 0.4, dln = std::log(fmax / fmin) / tones;
  PerMosa<Laser> p;
  for (Mosa m : all_mosas)
    for (std::size_t q = 0; q < tones; ++q) {
      const double f = fmin * std::exp(dln * (static_cast<double>(q) + 0.5));
      p[m].freq.push_back(f * (1.0 + 0.01 * u(gen) / (2 * std::numbers::pi)));
      p[m].amp.push_back(30.0 * std::sqrt(2.0 * f * dln));
      p[m].phase.push_back(u(gen));
    }
  Scenario s;
  s.delays.fs = scenario_fs;
  for (Mosa m : all_mosas) {
    auto& tau = s.delays.tau[m];
    auto& td = s.delays.tau_dot[m];
    tau.resize(scenario_samples);
    td.assign(scenario_samples, rate[m]);
    s.beatnotes.isi[m].resize(scenario_samples);
    s.beatnotes.rfi[m].resize(scenario_samples);
    for (std::size_t k = 0; k < scenario_samples; ++k) {
      const double t = static_cast<double>(k) / scenario_fs;
      tau[k] = tau0[m] + rate[m] * t;
      const double local = p[m](t);
      s.beatnotes.isi[m][k] = (1.0 - rate[m]) * p.distant(m)(t - tau[k]) - local;
      s.beatnotes.rfi[m][k] = p.adjacent(m)(t) - local;
    }
    s.beatnotes.tmi[m] = s.beatnotes.rfi[m];
  }
  double ss = 0.0;
  for (double v : s.beatnotes.isi[Mosa::m12]) ss += v * v;
  s.isi_rms = std::sqrt(ss / scenario_samples);
  return s;
}

double rms(const std::vector<double>& x, std::size_t a, std::size_t b) {
  double ss = 0.0;
  for (std::size_t k = a; k < b; ++k) ss += x[k] * x[k];
  return std::sqrt(ss / static_cast<double>(b - a));
}

double x_over_isi(const Scenario& s, const Delays& d, const Options& opt) {
  const Michelson m = michelson(s.beatnotes, d, opt);
  EXPECT_GT(m.last_valid - m.first_valid, scenario_samples - 400);
  return rms(m.x, m.first_valid, m.last_valid) / s.isi_rms;
}

TEST(LaserCancellation, SecondGenerationXSuppressesLaserNoise) {
  const Scenario s = make_setup();
  const double ratio = x_over_isi(s, s.delays, {});
  Options no_doppler;
  no_doppler.doppler = false;
  const double ratio_no_doppler = x_over_isi(s, s.delays, no_doppler);
  Delays swapped = s.delays;  // mutation: emitter and receiver exchanged
  for (Mosa m : all_mosas) {
    swapped.tau[m] = s.delays.tau.distant(m);
    swapped.tau_dot[m] = s.delays.tau_dot.distant(m);
  }
  const double ratio_swapped = x_over_isi(s, swapped, {});
  std::cout << "RMS(ISI_12) = " << s.isi_rms << " Hz; RMS(X)/RMS(ISI_12): " << ratio
            << "; without Doppler factors: " << ratio_no_doppler
            << "; tau_ij<->tau_ji swapped: " << ratio_swapped << "\n";
  EXPECT_LT(ratio, 1e-10);
  EXPECT_GT(ratio_no_doppler, 100.0 * ratio);
  EXPECT_GT(ratio_swapped, 100.0 * ratio);
}

}  // namespace
}  // namespace ttlsim::tdi
