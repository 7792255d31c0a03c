// App. B filtering: segment planning (margins, explicit fit windows, errors) and the band-pass
// applied zero-phase (gain |H|², no phase) or in one pass (gain |H|, phase arg H) on sinusoids.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "core/error.hpp"
#include "inference/filtering.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using test::fs;

TEST(Segment, DefaultMarginsCropTheValidRange) {
  const Segment s = plan_segment(FilterSpec{}, 10000, fs, 0.0, {100, 9900});
  EXPECT_EQ(s.filter_first, 100u);
  EXPECT_EQ(s.filter_last, 9900u);
  EXPECT_EQ(s.fit_first, 4100u);
  EXPECT_EQ(s.fit_last, 5900u);
  FilterSpec man;
  man.margin = margin_maneuver;
  const Segment m = plan_segment(man, 10000, fs, 0.0, {0, 10000});
  EXPECT_EQ(m.fit_first, 3000u);
  EXPECT_EQ(m.fit_last, 7000u);
}

TEST(Segment, StartupTransientIsDiscardedFirst) {
  FilterSpec spec;
  spec.transient = 500.0;
  const Segment s = plan_segment(spec, 20000, fs, 0.0, {100, 20000});
  EXPECT_EQ(s.filter_first, 2000u);
  EXPECT_EQ(s.fit_first, 6000u);
  spec.window = FitWindow{1400.0, 2000.0};  // 1400 − 1000 s margin < 500 s transient
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {0, 20000}), InputError);
  spec.window = FitWindow{1500.0, 2000.0};
  EXPECT_EQ(plan_segment(spec, 20000, fs, 0.0, {0, 20000}).filter_first, 2000u);
  spec.transient = -1.0;
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {0, 20000}), InputError);
}

TEST(Segment, ExplicitWindowInOutputTime) {
  FilterSpec spec;
  spec.window = FitWindow{1500.0, 1800.0};
  // Sample 0 at t = 50 s: t0 ↦ sample 5800, t1 ↦ 7000 (inclusive), margins of 4000 samples.
  const Segment s = plan_segment(spec, 20000, fs, 50.0, {0, 20000});
  EXPECT_EQ(s.fit_first, 5800u);
  EXPECT_EQ(s.fit_last, 7001u);
  EXPECT_EQ(s.filter_first, 1800u);
  EXPECT_EQ(s.filter_last, 11001u);
}

TEST(Segment, BadWindowsAndMarginsAreInputErrors) {
  FilterSpec spec;
  spec.window = FitWindow{900.0, 1800.0};  // t0 − margin before the data
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {0, 20000}), InputError);
  spec.window = FitWindow{1500.0, 4500.0};  // t1 + margin after the data (last sample at 4999.75 s)
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {0, 20000}), InputError);
  spec.window = FitWindow{1500.0, 1800.0};  // inside the series but not inside the valid samples
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {2100, 20000}), InputError);
  spec.window = FitWindow{1800.0, 1500.0};
  EXPECT_THROW(plan_segment(spec, 20000, fs, 0.0, {0, 20000}), InputError);
  FilterSpec big;
  big.margin = 3000.0;
  EXPECT_THROW(plan_segment(big, 20000, fs, 0.0, {0, 20000}), InputError);
  big.margin = -1.0;
  EXPECT_THROW(plan_segment(big, 20000, fs, 0.0, {0, 20000}), InputError);
  const Filter f = band_pass(FilterSpec{}, fs);
  std::vector<double> x(100);
  EXPECT_THROW(f.apply(x, Segment{0, 200, 10, 20}), InputError);
  FilterSpec bad;
  bad.f_high = 3.0;  // above Nyquist
  EXPECT_THROW(band_pass(bad, fs), InputError);
}

// A sinusoid through the band-pass: zero phase gives |H(f)|²·x, one pass |H|·x shifted by arg H,
// after the default 1000 s crop (the remaining start-up ringing is what the margin is for).
TEST(BandPass, SinusoidGainAndPhase) {
  const std::size_t n = 40000;
  const Segment s = plan_segment(FilterSpec{}, n, fs, 0.0, {0, n});
  for (bool zero_phase : {true, false}) {
    FilterSpec spec;
    spec.zero_phase = zero_phase;
    const Filter f = band_pass(spec, fs);
    for (double fr : {0.008, 0.015, 0.03, 0.05, 0.07, 0.12}) {
      std::vector<double> x(n);
      const double w = 2 * std::numbers::pi * fr;
      for (std::size_t k = 0; k < n; ++k) x[k] = std::cos(w * double(k) / fs + 0.7);
      const std::vector<double> y = f.apply(x, s);
      const std::complex<double> h = dsp::sos_response(f.sos(), fr, fs);
      const std::complex<double> g = zero_phase ? std::norm(h) : h;
      double worst = 0;
      for (std::size_t k = 0; k < y.size(); ++k) {
        const double t = double(k + s.fit_first) / fs;
        worst =
            std::max(worst, std::abs(y[k] - std::real(g * std::exp(std::complex<double>(0, w * t + 0.7)))));
      }
      std::cout << (zero_phase ? "zero-phase" : "one pass") << " f = " << fr << " Hz: |H| = " << std::abs(h)
                << ", max error after crop " << worst << "\n";
      EXPECT_LE(worst, 1e-7) << fr;
    }
  }
}

}  // namespace
}  // namespace ttlsim::inference
