// Kaiser FIR design against scipy (kaiserord + firwin golden taps) and the ADC design numbers of
// LISA Instrument (145 taps, beta ~ 25.5, 4.5 s delay at 16 Hz).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "dsp/decimator.hpp"
#include "dsp/fir_design.hpp"
#include "support/golden_files.hpp"

namespace ttlsim::dsp {
namespace {

struct Golden {
  std::size_t numtaps = 0;
  double beta = 0.0;
  std::vector<double> taps;
};

// kaiser_<name>.txt: comment "# numtaps N beta B", then one tap per line.
Golden read_golden(const std::string& name) {
  const auto path = ttlsim::testing::golden_path("dsp", "kaiser_" + name + ".txt");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open golden file " + path.string());
  Golden g;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# numtaps", 0) == 0) {
      std::istringstream ss(line.substr(2));
      std::string k1, k2;
      ss >> k1 >> g.numtaps >> k2 >> g.beta;
    } else if (!line.empty() && line[0] != '#') {
      g.taps.push_back(std::stod(line));
    }
  }
  return g;
}

struct KaiserCase {
  std::string name;
  double att, fp, fst, fs;
};

std::vector<KaiserCase> kaiser_cases() {
  return ttlsim::testing::golden_records("dsp", "kaiser_cases.txt", [](std::istringstream& ss) {
    KaiserCase c;
    ss >> c.name >> c.att >> c.fp >> c.fst >> c.fs;
    return c;
  });
}

TEST(BesselI0, KnownValues) {
  // Reference values from mpmath.besseli(0, x) at 50 digits, rounded to double.
  EXPECT_DOUBLE_EQ(bessel_i0(0.0), 1.0);
  EXPECT_NEAR(bessel_i0(1.0) / 1.2660658777520084, 1.0, 1e-15);
  EXPECT_NEAR(bessel_i0(10.0) / 2815.7166284662544, 1.0, 1e-15);
  EXPECT_NEAR(bessel_i0(25.0) / 5774560606.4663105, 1.0, 1e-15);
}

TEST(KaiserDesign, TapsMatchScipy) {
  const auto cs = kaiser_cases();
  ASSERT_EQ(cs.size(), 3u);
  for (const auto& c : cs) {
    const Golden g = read_golden(c.name);
    const KaiserOrder k = kaiser_order(c.att, c.fst - c.fp, c.fs);
    EXPECT_EQ(k.numtaps, g.numtaps) << c.name;
    EXPECT_NEAR(k.beta, g.beta, 1e-14) << c.name;
    const auto taps = kaiser_lowpass(c.att, c.fp, c.fst, c.fs);
    ASSERT_EQ(taps.size(), g.taps.size()) << c.name;
    double peak = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < taps.size(); ++i) {
      peak = std::max(peak, std::abs(g.taps[i]));
      worst = std::max(worst, std::abs(taps[i] - g.taps[i]));
    }
    EXPECT_LE(worst, 1e-12 * peak) << c.name;
    std::printf("%s: %zu taps, beta %.6f, max |tap - scipy| / max|tap| = %.2e\n", c.name.c_str(), taps.size(),
                k.beta, worst / peak);
  }
}

TEST(KaiserDesign, AdcDefaultNumbers) {
  const auto taps = kaiser_lowpass(240.0, 1.1, 2.9, 16.0);
  EXPECT_EQ(taps.size(), 145u);
  EXPECT_NEAR(kaiser_order(240.0, 1.8, 16.0).beta, 0.1102 * (240.0 - 8.7), 1e-15);  // 25.489
  double sum = 0.0;
  for (double t : taps) sum += t;
  EXPECT_NEAR(sum, 1.0, 145 * 1e-16);  // re-summing 145 normalised taps: L rounding errors
  for (std::size_t i = 0; i < taps.size(); ++i)
    EXPECT_EQ(taps[i], taps[taps.size() - 1 - i]);  // linear phase
  EXPECT_DOUBLE_EQ(DecimatingFir(taps, 4).delay_seconds(16.0), 4.5);
}

TEST(KaiserDesign, RejectsBadArguments) {
  EXPECT_THROW(kaiser_lowpass(5.0, 1.1, 2.9, 16.0), InputError);
  EXPECT_THROW(kaiser_lowpass(240.0, 2.9, 1.1, 16.0), InputError);
  EXPECT_THROW(kaiser_lowpass(240.0, 1.1, 9.0, 16.0), InputError);
  EXPECT_THROW(kaiser_lowpass(240.0, 0.0, 2.9, 16.0), InputError);
  EXPECT_THROW(kaiser_lowpass(240.0, 1.1, 2.9, -1.0), InputError);
  EXPECT_THROW(firwin_kaiser(0, 1.0, 5.0, 16.0), InputError);
}

}  // namespace
}  // namespace ttlsim::dsp
