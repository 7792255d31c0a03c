// The streaming decimating FIR (ADC, 16 Hz -> 4 Hz): block-size invariance, agreement with a
// direct convolution, and the gain it applies to sinusoids against the design's DTFT.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "dsp/decimator.hpp"
#include "dsp/fir_design.hpp"

namespace ttlsim::dsp {
namespace {

std::vector<double> test_signal(std::size_t n) {
  // Deterministic pseudo-random input (64-bit LCG, top 53 bits), independent of the noise module.
  std::vector<double> x(n);
  std::uint64_t s = 12345;
  for (double& v : x) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    v = static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
  }
  return x;
}

// DTFT of the taps in long double, independent of the filter code.
std::complex<long double> dtft(const std::vector<double>& h, double f, double fs) {
  std::complex<long double> acc = 0.0L;
  for (std::size_t m = 0; m < h.size(); ++m) {
    const long double ph = -2.0L * std::numbers::pi_v<long double> * f * static_cast<long double>(m) / fs;
    acc += static_cast<long double>(h[m]) * std::complex<long double>(std::cos(ph), std::sin(ph));
  }
  return acc;
}

TEST(DecimatingFir, BlockSizeInvariant) {
  const auto taps = kaiser_lowpass(240.0, 1.1, 2.9, 16.0);
  const auto x = test_signal(5003);
  DecimatingFir one(taps, 4);
  const auto whole = one.push(x);
  EXPECT_EQ(whole.size(), (5003u + 3u) / 4u);
  for (std::size_t first : {0u, 1u, 3u, 144u, 145u, 1000u}) {
    DecimatingFir f(taps, 4);
    std::vector<double> y;
    std::size_t pos = 0, len = first;
    while (pos < x.size()) {
      const std::size_t m = std::min(len, x.size() - pos);
      const auto part = f.push(std::span<const double>(x).subspan(pos, m));
      y.insert(y.end(), part.begin(), part.end());
      pos += m;
      len = (len * 7 + 5) % 211;  // includes empty blocks and blocks shorter than the filter
    }
    ASSERT_EQ(y.size(), whole.size());
    for (std::size_t i = 0; i < y.size(); ++i)
      ASSERT_EQ(y[i], whole[i]) << "first block " << first << " i " << i;
  }
}

// One sample per push computes every output alone; a whole push computes them four at a time in
// vector lanes from the polyphase rows. Both must give the same bits for every kind of filter:
// symmetric of odd and even length (paired taps, with and without a middle tap), asymmetric.
TEST(DecimatingFir, VectorLanesEqualSingleOutputs) {
  const std::vector<std::vector<double>> filters = {
      kaiser_lowpass(240.0, 1.1, 2.9, 16.0), {0.1, 0.3, -0.2, -0.2, 0.3, 0.1}, {0.1, -0.25, 0.5, 0.7, 0.3}};
  const auto x = test_signal(1001);
  for (const auto& taps : filters)
    for (int factor : {1, 2, 3, 4}) {
      DecimatingFir lanes(taps, factor), single(taps, factor);
      const auto whole = lanes.push(x);
      std::vector<double> y;
      for (double v : x) single.push(std::span<const double>(&v, 1), y);
      ASSERT_EQ(y.size(), whole.size());
      for (std::size_t i = 0; i < y.size(); ++i)
        ASSERT_EQ(y[i], whole[i]) << taps.size() << " taps, factor " << factor << ", output " << i;
    }
}

TEST(DecimatingFir, EqualsDirectConvolution) {
  const std::vector<double> taps = {0.1, -0.25, 0.5, 0.7, 0.3, -0.05, 0.02};
  const auto x = test_signal(200);
  for (int factor : {1, 3, 4}) {
    DecimatingFir f(taps, factor);
    const auto y = f.push(x);
    ASSERT_EQ(y.size(), (x.size() + factor - 1) / factor);
    for (std::size_t k = 0; k < y.size(); ++k) {
      long double want = 0.0L;
      const std::size_t n = k * factor;
      for (std::size_t m = 0; m < taps.size() && m <= n; ++m)
        want += static_cast<long double>(taps[m]) * x[n - m];
      EXPECT_NEAR(y[k], static_cast<double>(want), 1e-15) << factor << " " << k;
    }
  }
}

// Amplitude and phase of the decimated output of a sinusoid, by least squares after the start-up
// transient, against |H(f)| and the linear-phase delay of the design. Passband (<= 1.1 Hz): gain 1
// within the achieved ripple; stopband (>= 2.9 Hz, aliased into the 4 Hz output band): the
// achieved attenuation. Kaiser's empirical formulas, extrapolated to 240 dB, give 229.9 dB at the
// stopband edge (scipy freqz of the same taps: 3.2e-12) and a passband ripple of 2.7e-12.
TEST(DecimatingFir, AdcPassbandAndStopbandAgainstDesign) {
  const double fs = 16.0;
  const auto taps = kaiser_lowpass(240.0, 1.1, 2.9, fs);
  const double delay = DecimatingFir(taps, 4).delay_seconds(fs);
  double worst_pass = 0.0, worst_stop = 0.0;
  for (double f : {0.01, 0.1, 0.37, 0.8, 1.0, 1.1, 2.9, 3.3, 3.9, 4.7, 6.1, 7.9}) {
    std::vector<double> x(16000);
    // Phases in long double: in double, 2 pi f n / fs carries ~1e-11 rad of rounding at n ~ 1e4,
    // a broadband error that would swamp the 1e-12 stopband response being measured.
    constexpr long double two_pi = 2.0L * std::numbers::pi_v<long double>;
    for (std::size_t n = 0; n < x.size(); ++n) x[n] = static_cast<double>(std::sin(two_pi * f * n / fs));
    DecimatingFir dec(taps, 4);
    const auto y = dec.push(x);
    // Fit y_k = a sin(2 pi f (t_k - delay)) + b cos(...) over k with t_k = 4k/fs past the transient.
    double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
    for (std::size_t k = 100; k < y.size(); ++k) {
      const long double ph = two_pi * f * (4.0L * k / fs - delay);
      const double s = static_cast<double>(std::sin(ph)), c = static_cast<double>(std::cos(ph));
      ss += s * s, sc += s * c, cc += c * c, ys += y[k] * s, yc += y[k] * c;
    }
    const double det = ss * cc - sc * sc;
    const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
    const double gain = static_cast<double>(std::abs(dtft(taps, f, fs)));
    // Linear phase: the response is real (up to its sign) once the delay is removed.
    EXPECT_NEAR(std::hypot(a, b), gain, f < 2.0 ? 1e-13 : 1e-15) << f;
    if (f < 2.0) {
      EXPECT_NEAR(b, 0.0, 1e-13) << f;
      EXPECT_LE(std::abs(gain - 1.0), 3e-12) << f;
      worst_pass = std::max(worst_pass, std::abs(std::hypot(a, b) - 1.0));
    } else {
      EXPECT_LE(std::hypot(a, b), 3.3e-12) << f;  // >= 229.6 dB
      worst_stop = std::max(worst_stop, std::hypot(a, b));
    }
  }
  std::printf("ADC: max passband |gain - 1| = %.2e, max stopband gain = %.2e (%.1f dB)\n", worst_pass,
              worst_stop, -20.0 * std::log10(worst_stop));
}

TEST(DecimatingFir, RejectsBadArguments) {
  EXPECT_THROW(DecimatingFir({}, 4), InputError);
  EXPECT_THROW(DecimatingFir({1.0}, 0), InputError);
}

}  // namespace
}  // namespace ttlsim::dsp
