// The multi-series sosfiltfilt (four series in vector lanes, which the single-series call and so
// test_butterworth.cpp's scipy comparison also run through) against an independent scalar
// forward-backward pass built from the streaming SosFilter (direct form II transposed, one sample
// at a time): every output sample must be bit-identical, for band- and low-pass designs (odd
// section counts), crops and a series count that leaves lanes unused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <vector>

#include "core/error.hpp"
#include "dsp/butterworth.hpp"
#include "dsp/sos_filter.hpp"

namespace ttlsim::dsp {
namespace {

std::vector<double> series(std::size_t n, int i) {
  std::vector<double> x(n);
  std::uint64_t s = 0x9e3779b97f4a7c15ull * std::uint64_t(i + 1);
  for (std::size_t k = 0; k < n; ++k) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    const double u = double(s >> 11) * 0x1p-53 - 0.5;
    x[k] = std::sin(0.05 * double(k) * double(i + 1)) * std::pow(10.0, i - 2) + u;
  }
  return x;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// scipy sosfiltfilt (padtype 'odd', default padlen) written out with the scalar SosFilter.
std::vector<double> scalar_filtfilt(const Sos& sos, const std::vector<double>& x) {
  const std::size_t pad = sosfiltfilt_padlen(sos), n = x.size();
  std::vector<double> ext(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) ext[i] = 2.0 * x[0] - x[pad - i];
  std::copy(x.begin(), x.end(), ext.begin() + std::ptrdiff_t(pad));
  for (std::size_t i = 0; i < pad; ++i) ext[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  SosFilter f(sos);
  f.set_steady_state(ext.front());
  f.process(ext);
  std::reverse(ext.begin(), ext.end());
  f.set_steady_state(ext.front());
  f.process(ext);
  std::reverse(ext.begin(), ext.end());
  return std::vector<double>(ext.begin() + std::ptrdiff_t(pad), ext.begin() + std::ptrdiff_t(pad + n));
}

void expect_lanes_match(const Sos& sos, std::size_t n_series, std::size_t n, std::size_t offset,
                        std::size_t len) {
  std::vector<std::vector<double>> x, y(n_series, std::vector<double>(len));
  for (std::size_t i = 0; i < n_series; ++i) x.push_back(series(n, int(i)));
  const std::vector<std::span<const double>> in(x.begin(), x.end());
  const std::vector<std::span<double>> out(y.begin(), y.end());
  sosfiltfilt(sos, in, offset, out);
  for (std::size_t i = 0; i < n_series; ++i) {
    const std::vector<double> want = scalar_filtfilt(sos, x[i]);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < len; ++k) differ += !same_bits(y[i][k], want[offset + k]);
    EXPECT_EQ(differ, 0u) << "series " << i << " of " << n_series;
  }
}

TEST(SosfiltfiltLanes, BitIdenticalToScalarForwardBackward) {
  const Sos bp = butterworth(5, BandType::bandpass, {15e-3, 70e-3}, 4.0);
  const Sos lp = butterworth(5, BandType::lowpass, {70e-3}, 4.0);
  for (std::size_t n_series : {1u, 3u, 4u, 5u, 9u}) {
    expect_lanes_match(bp, n_series, 3000, 0, 3000);
    expect_lanes_match(lp, n_series, 3000, 250, 2000);
  }
}

TEST(SosfiltfiltLanes, RejectsMismatchedInputs) {
  const Sos bp = butterworth(5, BandType::bandpass, {15e-3, 70e-3}, 4.0);
  std::vector<double> a(500), b(400), o(500), short_x(33), short_o(33);
  const std::span<const double> two[] = {a, b};
  const std::span<double> outs[] = {o, o};
  EXPECT_THROW(sosfiltfilt(bp, two, 0, outs), InputError);  // lengths differ
  const std::span<const double> one[] = {a};
  const std::span<double> crop[] = {o};
  EXPECT_THROW(sosfiltfilt(bp, one, 1, crop), InputError);  // crop past the end
  EXPECT_THROW(sosfiltfilt(bp, one, 0, outs), InputError);  // counts differ
  const std::span<const double> tiny[] = {short_x};
  const std::span<double> tiny_out[] = {short_o};
  EXPECT_THROW(sosfiltfilt(bp, tiny, 0, tiny_out), InputError);  // n <= padlen (33)
}

}  // namespace
}  // namespace ttlsim::dsp
