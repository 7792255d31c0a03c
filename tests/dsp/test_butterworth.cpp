// Butterworth design, responses and SOS filtering against scipy golden vectors
// (tests/golden/make_golden.py) and against analytic properties of the Butterworth response.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "dsp/butterworth.hpp"
#include "dsp/sos_filter.hpp"
#include "support/golden_files.hpp"

namespace ttlsim::dsp {
namespace {

using ttlsim::testing::column;

double rel_rms(const std::vector<double>& got, const std::vector<double>& want) {
  EXPECT_EQ(got.size(), want.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    num += (got[i] - want[i]) * (got[i] - want[i]);
    den += want[i] * want[i];
  }
  return std::sqrt(num / den);
}

struct Design {
  std::string name;
  int order;
  BandType type;
  double fs;
  std::vector<double> cutoffs;
};

std::vector<Design> designs() {
  return ttlsim::testing::golden_records("dsp", "butter_designs.txt", [](std::istringstream& ss) {
    Design d;
    std::string type;
    ss >> d.name >> d.order >> type >> d.fs;
    d.type = type == "lowpass"    ? BandType::lowpass
             : type == "highpass" ? BandType::highpass
             : type == "bandpass" ? BandType::bandpass
                                  : BandType::bandstop;
    for (double c; ss >> c;) d.cutoffs.push_back(c);
    return d;
  });
}

TEST(Butterworth, GoldenDesignsCoverOrdersOneToEight) {
  const auto ds = designs();
  ASSERT_GE(ds.size(), 8u);
  std::vector<bool> seen(9, false);
  for (const auto& d : ds) seen.at(d.order) = true;
  for (int n = 1; n <= 8; ++n) EXPECT_TRUE(seen[n]) << "order " << n;
}

// Same pairing and ordering as scipy's zpk2sos: the sections agree coefficient by coefficient.
TEST(Butterworth, SectionsMatchScipy) {
  for (const auto& d : designs()) {
    const Sos sos = butterworth(d.order, d.type, d.cutoffs, d.fs);
    const auto want = testing::golden_rows("dsp", "butter_" + d.name + "_sos.txt");
    ASSERT_EQ(sos.sections.size(), want.size()) << d.name;
    for (std::size_t s = 0; s < want.size(); ++s) {
      for (std::size_t j = 0; j < 6; ++j) {
        EXPECT_NEAR(sos.sections[s][j], want[s][j], 1e-12 * std::max(1.0, std::abs(want[s][j])))
            << d.name << " section " << s << " coefficient " << j;
      }
    }
  }
}

TEST(Butterworth, ResponseMatchesScipyOn1000Frequencies) {
  for (const auto& d : designs()) {
    const Sos sos = butterworth(d.order, d.type, d.cutoffs, d.fs);
    const auto rows = testing::golden_rows("dsp", "butter_" + d.name + "_resp.txt");
    ASSERT_EQ(rows.size(), 1000u);
    double worst = 0.0;
    for (const auto& r : rows) {
      const std::complex<double> h = sos_response(sos, r[0], d.fs);
      worst = std::max(worst, std::abs(h - std::complex<double>(r[1], r[2])));
    }
    EXPECT_LE(worst, 1e-9) << d.name;
    std::printf("%s: max |H - H_scipy| = %.2e\n", d.name.c_str(), worst);
  }
}

TEST(SosFilter, SosfiltAndSosfiltfiltMatchScipy) {
  const auto x = column(testing::golden_rows("dsp", "input.txt"), 0);
  for (const auto& d : designs()) {
    const Sos sos = butterworth(d.order, d.type, d.cutoffs, d.fs);
    const auto y1 = column(testing::golden_rows("dsp", "butter_" + d.name + "_sosfilt.txt"), 0);
    const auto y2 = column(testing::golden_rows("dsp", "butter_" + d.name + "_sosfiltfilt.txt"), 0);
    const double e1 = rel_rms(sosfilt(sos, x), y1), e2 = rel_rms(sosfiltfilt(sos, x), y2);
    EXPECT_LE(e1, 1e-9) << d.name;
    EXPECT_LE(e2, 1e-9) << d.name;
    std::printf("%s: relative RMS sosfilt %.2e sosfiltfilt %.2e\n", d.name.c_str(), e1, e2);
  }
}

// The analysis band-pass of App. B: |H| = 1/sqrt(2) at both band edges (Butterworth -3 dB points
// are exact after prewarping), unit gain at the geometric centre, and 5 sections.
TEST(Butterworth, AnalysisBandpassEdgesAreMinus3dB) {
  const Sos sos = butterworth(5, BandType::bandpass, {15e-3, 70e-3}, 4.0);
  EXPECT_EQ(sos.sections.size(), 5u);
  EXPECT_NEAR(std::abs(sos_response(sos, 15e-3, 4.0)), 1.0 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(std::abs(sos_response(sos, 70e-3, 4.0)), 1.0 / std::sqrt(2.0), 1e-6);
  // Digital centre: the frequency whose prewarped value is the geometric mean of the warped edges.
  const double w1 = std::tan(std::numbers::pi * 15e-3 / 4.0), w2 = std::tan(std::numbers::pi * 70e-3 / 4.0);
  const double fc = 4.0 / std::numbers::pi * std::atan(std::sqrt(w1 * w2));
  EXPECT_NEAR(std::abs(sos_response(sos, fc, 4.0)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(sos_response(sos, 0.0, 4.0)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(sos_response(sos, 2.0, 4.0)), 0.0, 1e-12);
}

// Analytic magnitude of a digital Butterworth lowpass: |H|^2 = 1 / (1 + (tan(pi f/fs)/tan(pi fc/fs))^(2N)).
TEST(Butterworth, LowpassMagnitudeIsAnalytic) {
  for (int n : {1, 2, 3, 9, 12}) {
    const double fs = 10.0, fc = 1.3;
    const Sos sos = butterworth(n, BandType::lowpass, {fc}, fs);
    for (double f = 0.05; f < 5.0; f += 0.137) {
      const double r = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
      EXPECT_NEAR(std::abs(sos_response(sos, f, fs)), 1.0 / std::sqrt(1.0 + std::pow(r, 2 * n)), 1e-12)
          << "order " << n << " f " << f;
    }
  }
}

TEST(SosFilter, StreamingEqualsOneBlock) {
  const auto x = column(testing::golden_rows("dsp", "input.txt"), 0);
  const Sos sos = butterworth(7, BandType::bandpass, {0.05, 0.2}, 1.0);
  const auto whole = sosfilt(sos, x);
  SosFilter f(sos);
  std::vector<double> y(x.begin(), x.end());
  std::size_t pos = 0, len = 1;
  while (pos < y.size()) {
    const std::size_t m = std::min(len, y.size() - pos);
    f.process(std::span<double>(y).subspan(pos, m));
    pos += m;
    len = len * 3 % 97 + 1;
  }
  for (std::size_t i = 0; i < y.size(); ++i) ASSERT_EQ(y[i], whole[i]) << i;
}

// Constant input from the steady state stays constant (times the DC gain) from the first sample.
TEST(SosFilter, SteadyStateInitialConditions) {
  const Sos sos = butterworth(4, BandType::lowpass, {0.5}, 4.0);
  SosFilter f(sos);
  f.set_steady_state(2.5);
  std::vector<double> y(50, 2.5);
  f.process(y);
  for (double v : y) EXPECT_NEAR(v, 2.5, 1e-12);
}

TEST(SosFilter, PadlenAndShortSignal) {
  const Sos bp = butterworth(5, BandType::bandpass, {15e-3, 70e-3}, 4.0);
  EXPECT_EQ(sosfiltfilt_padlen(bp), 33u);  // scipy's sosfiltfilt: 3 * (2 * 5 + 1)
  const Sos lp = butterworth(3, BandType::lowpass, {0.2}, 1.0);
  EXPECT_EQ(sosfiltfilt_padlen(lp), 3u * (2 * 2 + 1 - 1));  // one first-order section
  std::vector<double> x(33, 1.0);
  EXPECT_THROW(sosfiltfilt(bp, x), InputError);
  x.push_back(1.0);
  EXPECT_NO_THROW(sosfiltfilt(bp, x));
}

TEST(Butterworth, RejectsBadArguments) {
  EXPECT_THROW(butterworth(0, BandType::lowpass, {0.1}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::lowpass, {0.5}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::lowpass, {-0.1}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::lowpass, {0.1, 0.2}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::bandpass, {0.1}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::bandpass, {0.3, 0.2}, 1.0), InputError);
  EXPECT_THROW(butterworth(2, BandType::highpass, {0.1}, 0.0), InputError);
  try {
    butterworth(2, BandType::lowpass, {3.0}, 4.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cutoff"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ttlsim::dsp
