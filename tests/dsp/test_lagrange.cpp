// Lagrange fractional delay: analytic oracles (sinusoids, polynomials) and edge bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dsp/lagrange.hpp"

namespace ttlsim::dsp {
namespace {

constexpr double fs = 4.0;

std::vector<double> sampled(std::size_t n, auto f) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = f(static_cast<double>(k) / fs);
  return x;
}

double max_error_on(const Shifted& r, std::span<const double> s, auto f) {
  double e = 0.0;
  for (std::size_t k = r.valid.first; k < r.valid.last; ++k)
    e = std::max(e, std::abs(r.y[k] - f(static_cast<double>(k) / fs + s[k])));
  return e;
}

// Order 31, f/fs = 0.05, fractional shift: error ≤ 1e-9.
TEST(Lagrange, Order31SinusoidConstantShift) {
  const double f0 = 0.05 * fs;
  auto sine = [&](double t) { return std::sin(2 * std::numbers::pi * f0 * t + 0.3); };
  const auto x = sampled(4000, sine);
  for (double s : {-8.3377, -0.125, 0.4, 3.71}) {
    const auto r = shift(x, fs, s, 31);
    ASSERT_GT(r.valid.size(), 3000u);
    const std::vector<double> sv(x.size(), s);
    const double e = max_error_on(r, sv, sine);
    EXPECT_LE(e, 1e-9) << "shift " << s;
  }
}

TEST(Lagrange, Order31SinusoidTimeVaryingShift) {
  const double f0 = 0.05 * fs;
  auto sine = [&](double t) { return std::cos(2 * std::numbers::pi * f0 * t - 1.1); };
  const std::size_t n = 20000;
  const auto x = sampled(n, sine);
  std::vector<double> s(n);  // delay ≈ 8.34 s changing by a few samples over the series
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / fs;
    s[k] = -8.34 - 1e-4 * t + 0.3 * std::sin(2 * std::numbers::pi * t / 3000.0);
  }
  const auto r = shift(x, fs, s, 31);
  ASSERT_GT(r.valid.size(), n - 100);
  EXPECT_LE(max_error_on(r, s, sine), 1e-9);
}

// The interpolator of order N reproduces every polynomial of degree ≤ N (this fixes the weights
// uniquely) and not degree N + 1 (the order is what it claims to be). Chebyshev polynomials T_d
// mapped onto the stencil stay ≤ 1 there, so the degree-(N+1) error is visible (≈ 1e-4 for N = 31).
TEST(Lagrange, ExactOnPolynomialsUpToOrder) {
  for (int order : {1, 3, 5, 31}) {
    for (int degree = 0; degree <= order + 1; ++degree) {
      const double tc = 80.5 / fs;                  // stencil centre
      const double scale = 0.5 * (order + 1) / fs;  // stencil half-width
      auto cheb = [&](double t) {
        const double u = (t - tc) / scale;
        double a = 1.0, b = u;
        if (degree == 0) return a;
        for (int d = 1; d < degree; ++d) {
          const double c = 2 * u * b - a;
          a = b;
          b = c;
        }
        return b;
      };
      const auto x = sampled(160, cheb);
      const double s = -0.37 / fs;  // target 80.63 → stencil around samples 80, 81
      const auto r = shift(x, fs, s, order);
      const std::size_t k = 81;
      ASSERT_TRUE(r.valid.contains(k));
      const double err = std::abs(r.y[k] - cheb(static_cast<double>(k) / fs + s));
      if (degree <= order)
        EXPECT_LE(err, 1e-12) << "order " << order << " degree " << degree;
      else
        EXPECT_GT(err, 1e-6) << "order " << order << " degree " << degree;
    }
  }
}

TEST(Lagrange, WeightsPartitionOfUnityAndNodeExact) {
  for (int order : {5, 31}) {
    for (double mu : {0.0, 0.25, 0.5, 0.999}) {
      const auto w = lagrange_weights(order, mu);
      ASSERT_EQ(w.size(), static_cast<std::size_t>(order + 1));
      double sum = 0.0;
      for (double v : w) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-13);
    }
    const auto w0 = lagrange_weights(order, 0.0);  // μ = 0 picks sample i0 exactly
    for (std::size_t j = 0; j < w0.size(); ++j)
      EXPECT_EQ(w0[j], j == static_cast<std::size_t>((order - 1) / 2) ? 1.0 : 0.0);
  }
}

TEST(Lagrange, IntegerShiftCopiesSamples) {
  std::vector<double> x(200);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(0.37 * k * k);  // rough data
  const auto r = shift(x, fs, -5.0 / fs, 31);
  for (std::size_t k = r.valid.first; k < r.valid.last; ++k) EXPECT_EQ(r.y[k], x[k - 5]);
}

// Stencil of order 31 covers i0 − 15 … i0 + 16; fs·s = −2.25 gives i0 = k − 3, so the valid
// samples are 18 ≤ k and k − 3 + 16 ≤ n − 1, i.e. [18, n − 13).
TEST(Lagrange, ValidRangeAndZerosOutside) {
  const std::size_t n = 100;
  const std::vector<double> x(n, 1.0);
  const auto r = shift(x, fs, -2.25 / fs, 31);
  EXPECT_EQ(r.valid.first, 18u);
  EXPECT_EQ(r.valid.last, n - 13);
  for (std::size_t k = 0; k < n; ++k) {
    if (r.valid.contains(k))
      EXPECT_NEAR(r.y[k], 1.0, 1e-13);
    else
      EXPECT_EQ(r.y[k], 0.0);
  }
  // The time-varying path gives the same range for the same constant shift.
  const std::vector<double> s(n, -2.25 / fs);
  const auto rv = shift(x, fs, s, 31);
  EXPECT_EQ(rv.valid.first, r.valid.first);
  EXPECT_EQ(rv.valid.last, r.valid.last);
  // A shift larger than the data leaves nothing valid.
  EXPECT_TRUE(shift(x, fs, -100.0 / fs, 31).valid.empty());
}

// accumulate_shifted on many targets at once (the kernel takes four at a time, sharing the weight
// loads) against one target per call, and assigned targets (some mixed with accumulating ones)
// against accumulation into zeros: every sample the same bits; and against a scalar sum
// written from the public weights (to rounding: the compiler may contract the kernels' scalar
// tails into fused multiply-adds). A time-varying shift whose integer part changes (blocks of both
// kernels), block lengths with every tail length, and a gain series.
TEST(Lagrange, ManyTargetsAreOneAtATimeBitForBit) {
  const std::size_t n = 5000, n_targets = 7;
  const int order = 31;
  std::vector<double> s(n), gain(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / fs;
    s[k] = -8.3 - 2.0e-3 * t + 0.1 * std::sin(1e-3 * t);
    gain[k] = 1.0 - 1e-8 * std::cos(2e-3 * t);
  }
  std::vector<std::vector<double>> x(n_targets);
  for (std::size_t i = 0; i < n_targets; ++i)
    x[i] = sampled(n, [&](double t) { return std::sin(0.3 * t * double(i + 1)) + 1e-3 * double(i) * t; });
  const auto factor = [](std::size_t i) { return 0.75 - 0.25 * double(i); };
  const ValidRange valid = shift_valid(s, fs, order);
  ASSERT_GT(valid.size(), n - 100);
  const FractionalShift fsh(fs, s, order);
  for (std::size_t len = valid.size() - 20; len <= valid.size(); ++len) {  // last block: every tail
    const ValidRange range{valid.first, valid.first + len};
    std::vector<std::vector<double>> all(n_targets, std::vector<double>(n, 0.5)), one = all;
    std::vector<ShiftTarget> targets;
    for (std::size_t i = 0; i < n_targets; ++i) {
      targets.push_back({x[i].data(), all[i].data(), factor(i)});
      const ShiftTarget single{x[i].data(), one[i].data(), factor(i)};
      accumulate_shifted(s, fs, order, std::span<const ShiftTarget>(&single, 1), gain, range);
    }
    accumulate_shifted(s, fs, order, targets, gain, range);
    // Assigned targets: the bits of accumulating into zeros, whatever y held (NaN here).
    std::vector<std::vector<double>> zero(n_targets, std::vector<double>(n, 0.0)),
        assigned(n_targets, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
    std::vector<ShiftTarget> into_zero, assigning;
    for (std::size_t i = 0; i < n_targets; ++i) {
      into_zero.push_back({x[i].data(), zero[i].data(), factor(i)});
      assigning.push_back({x[i].data(), assigned[i].data(), factor(i), i % 2 == 0});
      if (i % 2 == 1) std::fill(assigned[i].begin(), assigned[i].end(), 0.0);  // mixed with adds
    }
    accumulate_shifted(s, fs, order, into_zero, gain, range);
    accumulate_shifted(s, fs, order, assigning, gain, range);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n_targets; ++i)
      differ += std::memcmp(zero[i].data() + range.first, assigned[i].data() + range.first,
                            range.size() * sizeof(double)) != 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < n_targets; ++i)
      for (std::size_t k = range.first; k < range.last; ++k) {
        differ += all[i][k] != one[i][k];
        const std::vector<double> w = lagrange_weights(order, fsh.mu(k));
        double acc = 0.0;
        for (std::size_t j = 0; j <= std::size_t(order); ++j)
          acc += w[j] * x[i][std::size_t(fsh.start(k)) + j];
        worst = std::max(worst, std::abs(all[i][k] - (0.5 + factor(i) * gain[k] * acc)));
      }
    EXPECT_EQ(differ, 0u) << "range of " << len << " samples";
    EXPECT_LT(worst, 1e-14) << "range of " << len << " samples";
  }
}

TEST(Lagrange, RejectsEvenOrNonPositiveOrderAndBadSizes) {
  const std::vector<double> x(50, 0.0);
  EXPECT_THROW(shift(x, fs, 0.1, 4), std::invalid_argument);
  EXPECT_THROW(shift(x, fs, 0.1, 0), std::invalid_argument);
  const std::vector<double> s(49, 0.0);
  EXPECT_THROW(shift(x, fs, s, 5), std::invalid_argument);
}

}  // namespace
}  // namespace ttlsim::dsp
