#pragma once
// Synthetic inputs for the inference tests: Keplerian-like delays (constant unequal τ plus a small
// linear drift) and independent band-limited random angle rates per MOSA and angle; how far
// estimated coefficients are from the true ones.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/indexing.hpp"
#include "core/noise_stream.hpp"
#include "dsp/butterworth.hpp"
#include "dsp/sos_filter.hpp"
#include "inference/coefficients.hpp"
#include "inference/regressors.hpp"
#include "tdi/delays.hpp"

namespace ttlsim::inference::test {

inline constexpr double fs = 4.0;

// τ_ij(t) = τ0_ij + r_ij·t: arm lengths 2.46–2.55 Gm, the two directions differing by ~ms, drifts
// of ~10 m/s in range rate (τ̇ ~ 3e-8).
inline tdi::Delays kepler_like_delays(std::size_t n, bool drift = true) {
  const PerMosa<double> tau0{{8.301, 8.45, 8.1917, 8.3023, 8.4488, 8.1931}};
  const PerMosa<double> rate{{3e-8, -2e-8, 1e-8, 2.9e-8, -2.1e-8, 1.2e-8}};
  tdi::Delays d;
  d.fs = fs;
  for (Mosa m : all_mosas) {
    d.tau[m].resize(n);
    d.tau_dot[m].assign(n, drift ? rate[m] : 0.0);
    for (std::size_t k = 0; k < n; ++k) d.tau[m][k] = tau0[m] + (drift ? rate[m] : 0.0) * double(k) / fs;
  }
  return d;
}

inline tdi::Delays constant_delays(double tau, std::size_t n) {
  tdi::Delays d;
  d.fs = fs;
  for (Mosa m : all_mosas) {
    d.tau[m].assign(n, tau);
    d.tau_dot[m].assign(n, 0.0);
  }
  return d;
}

// Gaussian white noise band-limited by a causal order-2 Butterworth band-pass (f_lo–f_hi) and a
// zero-phase order-8 low-pass at 0.3 Hz (so that fractional delays are exact to ~1e-9), times amp.
inline std::vector<double> band_limited(std::size_t n, const std::string& name, double amp,
                                        std::uint64_t seed = 1, double f_lo = 5e-3, double f_hi = 0.2) {
  NoiseStream s(NoiseKey{seed, 77}, "test/inference/" + name);
  std::vector<double> x(n);
  s.gaussian(x);
  const dsp::Sos sos = dsp::butterworth(2, dsp::BandType::bandpass, {f_lo, f_hi}, fs);
  const dsp::Sos lp = dsp::butterworth(8, dsp::BandType::lowpass, {0.3}, fs);
  std::vector<double> y = dsp::sosfiltfilt(lp, dsp::sosfilt(sos, x));
  for (double& v : y) v *= amp;
  return y;
}

// Twelve independent series (amplitude amp [rad/s]).
inline AngleRates random_rates(std::size_t n, double amp, std::uint64_t seed = 1,
                               const std::string& tag = "rate") {
  AngleRates r;
  for (Mosa m : all_mosas) {
    r.eta[m] = band_limited(n, tag + "/eta" + std::string(name(m)), amp, seed);
    r.phi[m] = band_limited(n, tag + "/phi" + std::string(name(m)), amp, seed);
  }
  return r;
}

// Largest |a_k − b_k| relative to the largest |b_k|.
inline double max_rel(const Coefficients& a, const Coefficients& b) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < n_coeff; ++k)
    num = std::max(num, std::abs(a[k] - b[k])), den = std::max(den, std::abs(b[k]));
  return num / den;
}

}  // namespace ttlsim::inference::test
