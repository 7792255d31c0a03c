// The interferometry chain end to end: instrument noises at 16 Hz on Keplerian orbits,
// ADC to 4 Hz, second-generation TDI X. Checks: laser noise is suppressed far below the OMS noise
// in the TTL band (and the check fails when the Doppler factor is dropped), and the OMS and
// test-mass noises in X follow the analytic second-generation TDI noise (Babak et al. 2021).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/constants.hpp"
#include "dsp/welch.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "tdi/michelson.hpp"

using namespace ttlsim;
using namespace ttlsim::instrument;

namespace {
constexpr double day = 86400.0;
const InstrumentNoise levels{30.0, 6.35e-12, 1.42e-12, 3.32e-12, 3e-12, 2.4e-15};

struct XSpectrum {
  dsp::Spectrum s;
  double mean_tau = 0.0;
};

XSpectrum x_spectrum(const NoiseSwitches& on, bool doppler = true) {
  static const orbits::KeplerianOrbits orbits;
  InstrumentConfig cfg;
  cfg.levels = levels;
  cfg.noises = on;
  cfg.doppler = doppler;
  const InstrumentOutput out = simulate_instrument(
      orbits, TimeGrid{0.0, 1.0 / constants::fs_physics, std::size_t(day * 16)}, NoiseKey{11, 5}, cfg);
  const tdi::Michelson m = tdi::michelson(out.beatnotes, out.delays);
  const std::size_t first = m.first_valid + 400, last = m.last_valid - 400;
  if (m.last_valid < 800 || last <= first + (1u << 14))
    throw std::runtime_error("TDI valid range [" + std::to_string(m.first_valid) + ", " +
                             std::to_string(m.last_valid) + ") too short");
  XSpectrum r;
  r.s = dsp::welch(std::span<const double>(m.x).subspan(first, last - first), out.delays.fs,
                   dsp::WelchOptions{.nperseg = 1 << 14});
  for (Mosa l : all_mosas)
    for (double t : out.delays.tau[l]) r.mean_tau += t;
  r.mean_tau /= 6.0 * static_cast<double>(out.delays.tau[Mosa::m12].size());
  return r;
}

NoiseSwitches only(bool laser, bool isi, bool tm) {
  return NoiseSwitches{laser, isi, false, false, false, tm};
}

// Analytic second-generation X PSD (Babak et al. 2021, LISA-LCST-SGS-TN-001): 64 sin²(ωL) sin²(2ωL)[S_oms +
// (3 + cos 2ωL) S_acc].
double x2_analytic(double f, double L_over_c, double s_oms, double s_acc) {
  const double wl = 2.0 * constants::pi * f * L_over_c;
  return 64.0 * std::pow(std::sin(wl) * std::sin(2.0 * wl), 2) * (s_oms + (3.0 + std::cos(2.0 * wl)) * s_acc);
}

// Worst relative deviation of the band-summed simulated PSD from the analytic one over bands in
// [f0, f1] (each ×1.25 wide and at least 16 Welch bins, so each holds ~500 averaged periodogram
// values), skipping bands within 15 % (in frequency) of a TDI zero.
double worst_analytic_mismatch(const XSpectrum& x, double f0, double f1, const PsdShape& oms,
                               const PsdShape& acc) {
  const double zero_spacing = 1.0 / (4.0 * x.mean_tau);  // zeros of sin(ωL)·sin(2ωL)
  double worst = 0.0;
  const double df = x.s.f[1];
  for (double lo = f0, hi = 0.0; lo < f1; lo = hi) {
    hi = std::max(lo * 1.25, lo + 16.0 * df);
    bool near_zero = false;
    for (int n = 1; n * zero_spacing < 2 * f1; ++n)
      if (hi > n * zero_spacing * 0.85 && lo < n * zero_spacing * 1.15) near_zero = true;
    if (near_zero) continue;
    double sim = 0.0, ana = 0.0;
    for (std::size_t k = 1; k < x.s.f.size(); ++k) {
      const double f = x.s.f[k];
      if (f < lo || f >= hi) continue;
      sim += x.s.psd[k];
      ana += x2_analytic(f, x.mean_tau, oms.psd(f), acc.psd(f));
    }
    if (ana > 0.0) worst = std::max(worst, std::abs(sim / ana - 1.0));
  }
  return worst;
}
}  // namespace

TEST(InstrumentTdi, LaserNoiseSuppressedBelowOmsInTheTtlBand) {
  const XSpectrum laser = x_spectrum(only(true, false, false));
  const XSpectrum oms = x_spectrum(only(false, true, false));
  double worst = 0.0;  // worst ASD ratio laser/OMS over 5–200 mHz, per Welch bin
  double suppression = 0.0;
  for (std::size_t k = 1; k < laser.s.f.size(); ++k) {
    const double f = laser.s.f[k];
    if (f < 5e-3 || f > 0.2) continue;
    worst = std::max(worst, std::sqrt(laser.s.psd[k] / oms.s.psd[k]));
    // single-link laser noise ASD against the laser residual in X
    suppression = std::max(suppression, std::sqrt(laser.s.psd[k] / PsdShape::laser(levels.laser).psd(f)));
  }
  std::cout << "laser/OMS ASD in X over 5-200 mHz: worst " << worst
            << "; laser residual in X / single-link laser ASD: at most " << suppression << "\n";
  RecordProperty("laser_over_oms_worst", std::to_string(worst));
  RecordProperty("laser_suppression", std::to_string(suppression));
  EXPECT_LT(worst, 0.01);

  // Mutation: without the Doppler factor on the propagated beam the residual must exceed the bound.
  const XSpectrum broken = x_spectrum(only(true, false, false), /*doppler=*/false);
  double worst_broken = 0.0;
  for (std::size_t k = 1; k < broken.s.f.size(); ++k)
    if (broken.s.f[k] >= 5e-3 && broken.s.f[k] <= 0.2)
      worst_broken = std::max(worst_broken, std::sqrt(broken.s.psd[k] / oms.s.psd[k]));
  std::cout << "without the Doppler factor: worst laser/OMS " << worst_broken << "\n";
  EXPECT_GT(worst_broken, 0.01);
}

TEST(InstrumentTdi, OmsAndTestMassNoiseMatchAnalyticSecondGenerationX) {
  const XSpectrum oms = x_spectrum(only(false, true, false));
  const double e_oms =
      worst_analytic_mismatch(oms, 1e-3, 0.2, PsdShape::oms_frequency(levels.oms_isi), PsdShape{});
  const XSpectrum tm = x_spectrum(only(false, false, true));
  const double e_tm =
      worst_analytic_mismatch(tm, 1e-3, 0.2, PsdShape{}, PsdShape::test_mass_frequency(levels.testmass));
  std::cout << "X vs analytic TDI-2 noise over 1-200 mHz: OMS worst " << e_oms << ", test mass worst " << e_tm
            << "\n";
  EXPECT_LT(e_oms, 0.15);
  EXPECT_LT(e_tm, 0.15);
}
