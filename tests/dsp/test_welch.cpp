// Welch PSD and the Heinzel windows against scipy golden vectors (tests/golden/make_golden.py),
// Parseval's theorem and the ASD of white noise of known level.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "dsp/welch.hpp"
#include "dsp/windows.hpp"
#include "support/golden_files.hpp"

namespace ttlsim::dsp {
namespace {

using ttlsim::testing::column;

// Local Gaussian generator for the tests only (splitmix64 + Box-Muller): deterministic and
// independent of the project's noise streams.
class TestGauss {
 public:
  explicit TestGauss(std::uint64_t seed) : s_(seed) {}
  double operator()() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(next() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    have_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_;
  bool have_ = false;
  double spare_ = 0.0;
};

TEST(Windows, MatchScipyAndHeinzel) {
  for (std::size_t n : {16u, 17u, 256u}) {
    for (Window w : {Window::nuttall4, Window::nuttall4c, Window::hann}) {
      const auto want = column(
          testing::golden_rows("dsp", "window_" + window_name(w) + "_" + std::to_string(n) + ".txt"), 0);
      const auto got = window(w, n);
      ASSERT_EQ(got.size(), n);
      for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(got[k], want[k], 1e-14) << window_name(w) << " " << k;
    }
  }
  // Periodic form: w[0] is the window's zero, the peak (= sum of |c_j|) sits at k = n/2.
  const auto w = window(Window::nuttall4, 64);
  EXPECT_NEAR(w[0], 0.0, 1e-16);
  EXPECT_NEAR(w[32], 1.0, 1e-15);
  EXPECT_EQ(recommended_overlap(Window::nuttall4), 0.705);
  EXPECT_EQ(recommended_overlap(Window::nuttall4c), 0.656);
  EXPECT_EQ(recommended_overlap(Window::hann), 0.5);
  EXPECT_EQ(window_from_name("nuttall4c"), Window::nuttall4c);
  EXPECT_THROW(window_from_name("blackman"), InputError);
}

struct WelchCase {
  std::string name, window;
  std::size_t nperseg, noverlap;
  double fs;
};

std::vector<WelchCase> welch_cases() {
  return ttlsim::testing::golden_records("dsp", "welch_cases.txt", [](std::istringstream& ss) {
    WelchCase c;
    ss >> c.name >> c.window >> c.nperseg >> c.noverlap >> c.fs;
    return c;
  });
}

double max_rel(const std::vector<double>& got, const std::vector<double>& want) {
  EXPECT_EQ(got.size(), want.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < want.size(); ++i) worst = std::max(worst, std::abs(got[i] / want[i] - 1.0));
  return worst;
}

// The options path (window, default overlap, navg) reproduces the segmenting that the golden
// file was made with, and the PSD agrees bin by bin.
TEST(Welch, MatchesScipyOnIdenticalSegmenting) {
  const auto x = column(testing::golden_rows("dsp", "welch_input.txt"), 0);
  const auto cs = welch_cases();
  ASSERT_EQ(cs.size(), 5u);
  for (const auto& c : cs) {
    WelchOptions o;
    o.window = window_from_name(c.window);
    if (c.name == "n4_navg10") {
      o.navg = 10;
    } else {
      o.nperseg = c.nperseg;
    }
    if (c.noverlap == 0) o.overlap = 0.0;
    const Spectrum s = welch(x, c.fs, o);
    EXPECT_EQ(s.nperseg, c.nperseg) << c.name;
    EXPECT_EQ(s.noverlap, c.noverlap) << c.name;
    const auto want = testing::golden_rows("dsp", "welch_" + c.name + ".txt");
    const auto f = column(want, 0);
    ASSERT_EQ(s.f.size(), f.size()) << c.name;
    for (std::size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(s.f[k], f[k], 1e-14 * c.fs) << c.name;
    const double err = max_rel(s.psd, column(want, 1));
    EXPECT_LE(err, 1e-12) << c.name;
    std::printf("%s: max relative PSD difference to scipy %.2e (%zu segments)\n", c.name.c_str(), err,
                s.n_segments);
  }
}

TEST(Welch, ExplicitWindowArrayMatchesScipy) {
  const auto x = column(testing::golden_rows("dsp", "welch_input.txt"), 0);
  const auto w = column(testing::golden_rows("dsp", "window_nuttall4_256.txt"), 0);
  const Spectrum s = welch(x, 4.0, w, 180);
  EXPECT_LE(max_rel(s.psd, column(testing::golden_rows("dsp", "welch_n4_256.txt"), 1)), 1e-12);
}

// N_avg semantics: nperseg = floor(N / navg); with overlap more than navg segments are averaged.
TEST(Welch, NavgSegmenting) {
  std::vector<double> x(8003, 0.0);
  TestGauss g(3);
  for (double& v : x) v = g();
  WelchOptions o;
  o.navg = 10;
  const Spectrum s = welch(x, 1.0, o);
  EXPECT_EQ(s.nperseg, 800u);
  EXPECT_EQ(s.noverlap, 564u);   // floor(0.705 * 800 + 0.5)
  EXPECT_EQ(s.n_segments, 31u);  // floor((8003 - 564) / 236) = floor(31.5)
  o.overlap = 0.0;
  EXPECT_EQ(welch(x, 1.0, o).n_segments, 10u);
}

// Parseval per segment: sum_k PSD_k df equals the window-weighted variance
// sum_i (x_i - mean)^2 w_i^2 / sum_i w_i^2, averaged over the same segments (time domain, no FFT).
TEST(Welch, ParsevalIdentity) {
  const auto x = column(testing::golden_rows("dsp", "welch_input.txt"), 0);
  for (std::size_t nperseg : {256u, 333u}) {
    WelchOptions o;
    o.nperseg = nperseg;
    const double fs = 4.0;
    const Spectrum s = welch(x, fs, o);
    double integral = 0.0;
    for (double p : s.psd) integral += p * fs / static_cast<double>(nperseg);
    const auto w = window(Window::nuttall4, nperseg);
    double sw2 = 0.0;
    for (double v : w) sw2 += v * v;
    double var = 0.0;
    for (std::size_t seg = 0; seg < s.n_segments; ++seg) {
      const double* d = x.data() + seg * (nperseg - s.noverlap);
      double m = 0.0;
      for (std::size_t i = 0; i < nperseg; ++i) m += d[i];
      m /= static_cast<double>(nperseg);
      for (std::size_t i = 0; i < nperseg; ++i) var += (d[i] - m) * (d[i] - m) * w[i] * w[i] / sw2;
    }
    var /= static_cast<double>(s.n_segments);
    EXPECT_NEAR(integral / var, 1.0, 1e-12) << nperseg;
  }
}

// 1e6 samples of white noise with one-sided ASD 1 (sigma = sqrt(fs/2)): the Welch ASD is 1
// within 3 % in every bin of the band (bins 0..3 are lowered by the per-segment mean removal
// under the Nuttall4 main lobe, the Nyquist bin is not doubled), and the PSD integrates to the
// variance.
TEST(Welch, WhiteNoiseHasUnitAsdAndParseval) {
  const double fs = 4.0;
  const std::size_t n = 1000000;
  std::vector<double> x(n);
  TestGauss g(20261213);
  for (double& v : x) v = std::sqrt(fs / 2.0) * g();
  WelchOptions o;
  o.nperseg = 256;
  const Spectrum s = welch(x, fs, o);
  const auto asd = s.asd();
  double worst = 0.0;
  for (std::size_t k = 4; k + 1 < asd.size(); ++k) worst = std::max(worst, std::abs(asd[k] - 1.0));
  EXPECT_LE(worst, 0.03);
  double integral = 0.0, var = 0.0;
  for (double p : s.psd) integral += p * fs / 256.0;
  for (double v : x) var += v * v;
  var /= static_cast<double>(n);
  // The mean removal takes |W(k)|^2 / (nperseg sum w^2) of bin k (0.43, 2 x 0.24, 2 x 0.039, ...):
  // sum_k |W(k)|^2 = nperseg sum w^2, so exactly one of the nperseg two-sided bins is lost.
  EXPECT_NEAR(integral / var, 1.0 - 1.0 / 256.0, 2e-3);
  std::printf("white noise: max |ASD - 1| = %.4f over bins 4..%zu, integral/variance = %.5f\n", worst,
              asd.size() - 2, integral / var);
}

// White noise of one-sided ASD 1 plus a tone 1e4 times stronger near Nyquist (0.45 fs, off the
// bin grid), as TDI-X carries uncancelled aliased laser noise above the ADC passband. The plain
// segment mean picks the tone up through the rectangular window's sidelobes (its amplitude
// ~ A / (N sin(pi f0/fs)) ~ 2.5 here) and removing it puts a line under the Nuttall4 main lobe:
// bins 0..2 sit 15-40 times (in ASD) above the noise. The window-weighted mean sees the tone
// through the window's own sidelobes (< -90 dB): the DC bin vanishes and bins 1..3 stay at the
// white level (lowered, as for plain white noise, by at most the main-lobe share of the removal).
TEST(Welch, WindowMeanDetrendKeepsNearNyquistContentOutOfTheLowestBins) {
  const double fs = 4.0;
  const std::size_t n = 200000, nperseg = 4096;
  const double f0 = (0.45 * static_cast<double>(nperseg) + 0.3) * fs / static_cast<double>(nperseg);
  std::vector<double> x(n);
  TestGauss g(11);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] =
        std::sqrt(fs / 2.0) * g() + 1e4 * std::sin(2.0 * std::numbers::pi * f0 * static_cast<double>(i) / fs);
  }
  WelchOptions o;
  o.nperseg = nperseg;
  const auto plain = welch(x, fs, o).asd();
  o.detrend = Detrend::window_mean;
  const auto weighted = welch(x, fs, o).asd();
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GE(plain[k], 10.0) << "bin " << k;
  EXPECT_LE(weighted[0], 1e-6);
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_GE(weighted[k], 0.3) << "bin " << k;
    EXPECT_LE(weighted[k], 1.3) << "bin " << k;
  }
  // Away from the main lobe and from the tone both detrends give the white level.
  for (std::size_t k = 8; k < 800; ++k) {
    EXPECT_NEAR(weighted[k], 1.0, 0.25) << "bin " << k;
    EXPECT_NEAR(plain[k], weighted[k], 1e-6 * plain[k] + 1e-3) << "bin " << k;
  }
  std::printf("tone at %.4f Hz: bins 0..3 plain %.3g %.3g %.3g %.3g, window-mean %.3g %.3g %.3g %.3g\n", f0,
              plain[0], plain[1], plain[2], plain[3], weighted[0], weighted[1], weighted[2], weighted[3]);
}

// Plans for new lengths created concurrently from two threads (the planner is serialised by the
// mutex) give the same bits as later serial calls.
TEST(Welch, BitStableAndThreadSafe) {
  const auto x = column(testing::golden_rows("dsp", "welch_input.txt"), 0);
  WelchOptions a, b;
  a.nperseg = 611;
  b.nperseg = 733;
  Spectrum ta, tb;
  std::thread t1([&] { ta = welch(x, 4.0, a); });
  std::thread t2([&] { tb = welch(x, 4.0, b); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta.psd, welch(x, 4.0, a).psd);
  EXPECT_EQ(tb.psd, welch(x, 4.0, b).psd);
}

TEST(Welch, RejectsBadOptions) {
  std::vector<double> x(100, 1.0);
  WelchOptions o;
  EXPECT_THROW(welch(x, 1.0, o), InputError);  // neither nperseg nor navg
  o.nperseg = 10;
  o.navg = 2;
  EXPECT_THROW(welch(x, 1.0, o), InputError);  // both
  o.navg = 0;
  o.overlap = 1.0;
  EXPECT_THROW(welch(x, 1.0, o), InputError);
  o.overlap = -1;
  o.nperseg = 101;
  EXPECT_THROW(welch(x, 1.0, o), InputError);
  o.nperseg = 10;
  EXPECT_THROW(welch(x, 0.0, o), InputError);
  o.nperseg = 0;
  o.navg = 51;
  EXPECT_THROW(welch(x, 1.0, o), InputError);
}

}  // namespace
}  // namespace ttlsim::dsp
