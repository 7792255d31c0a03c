// PsdShape factories (paper App. A noises) and ShapedNoise: streaming, piece independence,
// stationarity from the first sample, and the variance of each discrete process against the
// integral of its analytic PSD. The Welch-ASD checks are in tests/noise_spectra/.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/shaped_noise.hpp"

using namespace ttlsim;

namespace {

constexpr double two_pi = 2.0 * constants::pi;
const double test_frequencies[] = {1e-5, 1e-4, 4e-4, 1e-3, 2e-3, 8e-3, 3e-2, 0.1, 1.0, 8.0};

std::vector<double> realization(const NoiseStream& s, const PsdShape& shape, double fs, std::size_t n,
                                double f_min = 1e-5) {
  ShapedNoise noise(s, shape, fs, f_min);
  std::vector<double> x(n);
  noise.generate(x);
  return x;
}

// ∫₀^{fs/2} S(f) df by composite Simpson on a uniform grid (the integrand is smooth and finite).
double integrate_psd(const ShapedNoise& noise, double fs, std::size_t intervals) {
  const double h = fs / 2.0 / static_cast<double>(intervals);
  auto s = [&](double f) { return noise.discrete_psd(f == 0.0 ? 1e-300 : f); };
  double sum = s(0.0) + s(fs / 2.0);
  for (std::size_t k = 1; k < intervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * s(h * static_cast<double>(k));
  return sum * h / 3.0;
}

}  // namespace

TEST(PsdShape, LaserMatchesItsProductForm) {
  const PsdShape s = PsdShape::laser(30.0);
  for (double f : test_frequencies) {
    EXPECT_NEAR(s.psd(f), 900.0 * (1.0 + std::pow(2e-3 / f, 4)), 1e-12 * s.psd(f));
  }
  EXPECT_NEAR(s.asd(1.0), 30.0, 1e-9);
  EXPECT_NEAR(s.asd(2e-3), 30.0 * std::sqrt(2.0), 1e-9);
}

TEST(PsdShape, DisplacementNoisesInFrequencyUnits) {
  // ν0·(2πf/c)·x·√(1 + (2 mHz/f)⁴), paper App. A levels.
  for (double x : {6.35e-12, 1.42e-12, 3.32e-12, 3.0e-12}) {
    const PsdShape oms = PsdShape::oms_frequency(x);
    const PsdShape backlink = PsdShape::backlink_frequency(x);
    for (double f : test_frequencies) {
      const double asd =
          constants::nu0 * two_pi * f / constants::c * x * std::sqrt(1.0 + std::pow(2e-3 / f, 4));
      EXPECT_NEAR(oms.asd(f), asd, 1e-12 * asd);
      EXPECT_NEAR(backlink.asd(f), asd, 1e-12 * asd);
    }
  }
  // ISI OMS at 10 mHz: 2.816e14 Hz · 2π·0.01 Hz / c · 6.35 pm/√Hz · √(1 + 0.2⁴) ≈ 3.7507e-7 Hz/√Hz.
  EXPECT_NEAR(PsdShape::oms_frequency(6.35e-12).asd(1e-2), 3.7507e-7, 1e-11);
}

TEST(PsdShape, TestMassAccelerationAsVelocityAndFrequency) {
  const double a = 2.4e-15;
  const PsdShape v = PsdShape::test_mass_velocity(a);
  const PsdShape nu = PsdShape::test_mass_frequency(a);
  for (double f : test_frequencies) {
    const double acc = a * std::sqrt(1.0 + std::pow(0.4e-3 / f, 2)) * std::sqrt(1.0 + std::pow(f / 8e-3, 4));
    const double vel = acc / (two_pi * f);
    EXPECT_NEAR(v.asd(f), vel, 1e-12 * vel);
    EXPECT_NEAR(nu.asd(f), constants::nu0 / constants::c * vel, 1e-12 * constants::nu0 / constants::c * vel);
  }
  // All four power laws are present.
  EXPECT_GT(v.a_m4, 0.0);
  EXPECT_GT(v.a_m2, 0.0);
  EXPECT_GT(v.a_0, 0.0);
  EXPECT_GT(v.a_p2, 0.0);
}

TEST(PsdShape, ScalingAndSums) {
  const PsdShape a = PsdShape::laser(30.0);
  const PsdShape b = PsdShape::oms_frequency(6.35e-12);
  for (double f : test_frequencies) {
    EXPECT_NEAR((a + b).psd(f), a.psd(f) + b.psd(f), 1e-12 * (a.psd(f) + b.psd(f)));
    EXPECT_NEAR(a.scaled(3.0).asd(f), 3.0 * a.asd(f), 1e-12 * 3.0 * a.asd(f));
  }
  EXPECT_DOUBLE_EQ(PsdShape::white(2.0).psd(0.37), 4.0);
}

TEST(ShapedNoise, DiscretePsdFollowsTheTargetWellBelowNyquistAndAboveFmin) {
  // The documented accuracy: (πf/fs)²/3 per difference or integrator, f_min²/f² per integrator.
  const double fs = 16.0, f_min = 1e-5;
  const PsdShape shapes[] = {PsdShape::laser(30.0),
                             PsdShape::oms_frequency(6.35e-12),
                             PsdShape::test_mass_velocity(2.4e-15),
                             {1.0, 0, 0, 0},
                             {0, 1.0, 0, 0},
                             {0, 0, 0, 1.0}};
  for (const PsdShape& shape : shapes) {
    const ShapedNoise noise(NoiseStream({1, 2}, "x"), shape, fs, f_min);
    for (double f = 10.0 * f_min; f <= fs / 18.0; f *= 1.1) {
      EXPECT_NEAR(noise.discrete_psd(f) / shape.psd(f), 1.0, 0.021) << "f = " << f;
    }
  }
}

TEST(ShapedNoise, BlockSizesDoNotChangeTheRealization) {
  const PsdShape shape = PsdShape::test_mass_velocity(2.4e-15);  // all four pieces
  const NoiseStream stream({11, 3}, "tm/12");
  const std::size_t n = 20000;
  const std::vector<double> whole = realization(stream, shape, 16.0, n);

  ShapedNoise noise(stream, shape, 16.0);
  std::vector<double> blocks(n);
  std::size_t i = 0;
  // Irregular sizes, including empty blocks and blocks longer than the internal chunk.
  for (std::size_t len : {0u, 1u, 3u, 4096u, 5000u, 1u, 0u, 777u, 2u}) {
    noise.generate(std::span(blocks).subspan(i, len));
    i += len;
  }
  while (i < n) {
    const std::size_t len = std::min<std::size_t>(333, n - i);
    noise.generate(std::span(blocks).subspan(i, len));
    i += len;
  }
  EXPECT_EQ(noise.position(), n);
  EXPECT_EQ(whole, blocks);
}

TEST(ShapedNoise, PiecesAreIndependentOfEachOther) {
  // Each piece draws from its own substream: the full noise is the sum of the pieces generated alone.
  const PsdShape full = PsdShape::test_mass_velocity(2.4e-15);
  const NoiseStream stream({5, 9}, "tm/31");
  const std::size_t n = 5000;
  const std::vector<double> x = realization(stream, full, 16.0, n);
  const std::vector<double> w = realization(stream, {0, 0, full.a_0, 0}, 16.0, n);
  const std::vector<double> d = realization(stream, {0, 0, 0, full.a_p2}, 16.0, n);
  const std::vector<double> i1 = realization(stream, {0, full.a_m2, 0, 0}, 16.0, n);
  const std::vector<double> i2 = realization(stream, {full.a_m4, 0, 0, 0}, 16.0, n);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(x[k], ((w[k] + d[k]) + i1[k]) + i2[k]);

  // The white piece is σ = A·√(fs/2) times the Gaussians of substream "white".
  NoiseStream white = stream.substream("white");
  const double sigma = std::sqrt(full.a_0 * 8.0);
  for (std::size_t k = 0; k < 100; ++k) EXPECT_EQ(w[k], sigma * white.gaussian());
}

TEST(ShapedNoise, VarianceOfEachPieceIsTheIntegralOfItsPsd) {
  // Time average over one long realization against ∫ S_discrete df (the filters and their gains
  // against the frequency-domain formula). f_min = 1e-3 Hz at fs = 1 Hz keeps the correlation
  // time of the integrators (≈ 1/(2π f_min) = 160 samples) short against N.
  const double fs = 1.0, f_min = 1e-3;
  const std::size_t n = 1 << 21;
  const PsdShape pieces[] = {{0, 0, 2.0, 0}, {0, 0, 0, 3.0}, {0, 1e-6, 0, 0}, {1e-12, 0, 0, 0}};
  const double tolerance[] = {0.01, 0.01, 0.05, 0.10};  // ≈ 5σ of the estimator for each process
  for (std::size_t p = 0; p < 4; ++p) {
    const NoiseStream stream({21, p}, "variance");
    const std::vector<double> x = realization(stream, pieces[p], fs, n, f_min);
    double var = 0.0;
    for (double v : x) var += v * v;
    var /= static_cast<double>(n);
    const double expected = integrate_psd(ShapedNoise(stream, pieces[p], fs, f_min), fs, 1 << 20);
    EXPECT_NEAR(var / expected, 1.0, tolerance[p]) << "piece " << p;
  }
}

TEST(ShapedNoise, StationaryFromTheFirstSample) {
  // Ensemble over M independent tasks: the variance at sample 0 equals the variance long after
  // the start (and the integral of the PSD); a filter started from rest would start at ~0.
  const double fs = 1.0, f_min = 1e-3;
  const std::size_t m = 4000, late = 2000;
  const PsdShape pieces[] = {{0, 1e-6, 0, 0}, {1e-12, 0, 0, 0}, {0, 0, 0, 3.0}};
  for (const PsdShape& shape : pieces) {
    double var0 = 0.0, var_late = 0.0;
    std::vector<double> x(late + 1);
    for (std::size_t k = 0; k < m; ++k) {
      ShapedNoise noise(NoiseStream({77, k}, "stationary"), shape, fs, f_min);
      noise.generate(x);
      var0 += x.front() * x.front();
      var_late += x.back() * x.back();
    }
    var0 /= static_cast<double>(m);
    var_late /= static_cast<double>(m);
    const double expected =
        integrate_psd(ShapedNoise(NoiseStream({0, 0}, "s"), shape, fs, f_min), fs, 1 << 20);
    // Standard error of an ensemble variance: √(2/M) ≈ 2.2 %.
    EXPECT_NEAR(var0 / expected, 1.0, 5.0 * std::sqrt(2.0 / m));
    EXPECT_NEAR(var_late / expected, 1.0, 5.0 * std::sqrt(2.0 / m));
  }
}

TEST(ShapedNoise, RejectsBadParameters) {
  const NoiseStream s({1, 1}, "bad");
  EXPECT_THROW(ShapedNoise(s, PsdShape::white(1.0), 0.0), InputError);
  EXPECT_THROW(ShapedNoise(s, PsdShape::white(1.0), 16.0, 0.0), InputError);
  EXPECT_THROW(ShapedNoise(s, PsdShape::white(1.0), 16.0, 8.0), InputError);
  EXPECT_THROW(ShapedNoise(s, PsdShape{0, -1.0, 0, 0}, 16.0), InputError);
  EXPECT_THROW(ShapedNoise(s, PsdShape{0, 0, std::nan(""), 0}, 16.0), InputError);
}
