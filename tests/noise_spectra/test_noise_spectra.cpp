// Each shaped noise of the paper's App. A (and each power-law piece alone): the Welch ASD
// (Nuttall4, recommended overlap; ttlsim::dsp::welch) of a long realization matches the continuous
// target ASD within 10 % over the decades where the model is defined — from 10·f_min up to fs/10.
// The discretisation depends only on f/fs and f/f_min, so two sampling rates cover the band with
// enough Welch bins per band that the statistical scatter (≲ 2 % in ASD) stays far below the
// tolerance: fs = 0.25 Hz reaches 1e-4 … 0.025 Hz, fs = 16 Hz (the physics rate) 0.01 … 1.6 Hz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "core/shaped_noise.hpp"
#include "dsp/welch.hpp"

using namespace ttlsim;

namespace {

struct Case {
  std::string name;
  PsdShape shape;
};

const Case cases[] = {
    {"white", PsdShape::white(1.0)},
    {"f^2", {0, 0, 0, 1.0}},
    {"f^-2", {0, 1e-6, 0, 0}},
    {"f^-4", {1e-12, 0, 0, 0}},
    {"laser 30 Hz/rtHz", PsdShape::laser(30.0)},
    {"OMS ISI 6.35 pm/rtHz", PsdShape::oms_frequency(6.35e-12)},
    {"backlink 3 pm/rtHz", PsdShape::backlink_frequency(3e-12)},
    {"test mass 2.4 fm/s^2/rtHz (velocity)", PsdShape::test_mass_velocity(2.4e-15)},
};

// Largest |ASD_welch/ASD_target − 1| over bands of 1/5 decade in [f_lo, f_hi]; in each band the
// Welch PSD and the target are averaged over the same bins.
double worst_asd_error(const Case& c, double fs, std::size_t nperseg, double f_lo, double f_hi,
                       std::uint64_t task) {
  const std::size_t n = std::size_t{1} << 22;
  ShapedNoise noise(NoiseStream({2026, task}, "noise-spectra"), c.shape, fs);
  std::vector<double> x(n);
  noise.generate(x);
  const dsp::Spectrum s = dsp::welch(x, fs, dsp::WelchOptions{.nperseg = nperseg});
  double worst = 0.0;
  const double ratio = std::pow(10.0, 0.2);
  for (double lo = f_lo; lo * ratio <= f_hi * 1.0001; lo *= ratio) {
    double sum_welch = 0.0, sum_target = 0.0;
    std::size_t bins = 0;
    for (std::size_t k = 1; k < s.f.size(); ++k) {
      if (s.f[k] >= lo && s.f[k] < lo * ratio) {
        sum_welch += s.psd[k];
        sum_target += c.shape.psd(s.f[k]);
        ++bins;
      }
    }
    EXPECT_GE(bins, 3u) << c.name << " band at " << lo << " Hz";
    const double err = std::abs(std::sqrt(sum_welch / sum_target) - 1.0);
    EXPECT_LT(err, 0.10) << c.name << ", fs = " << fs << " Hz, band " << lo << "–" << lo * ratio << " Hz";
    worst = std::max(worst, err);
  }
  return worst;
}

}  // namespace

TEST(NoiseSpectra, LowFrequencyDecades) {
  // f_min = 1e-5 Hz (default), fs = 0.25 Hz: 1e-4 … 0.025 Hz, segments of 2^18 samples (bin 0.95 µHz).
  std::uint64_t task = 0;
  for (const Case& c : cases) {
    const double worst = worst_asd_error(c, 0.25, std::size_t{1} << 18, 1e-4, 0.025, task++);
    std::cout << c.name << ": worst band ASD error " << 100.0 * worst << " % (1e-4–0.025 Hz, fs = 0.25 Hz)\n";
  }
}

TEST(NoiseSpectra, PhysicsRateSixteenHertz) {
  // fs = 16 Hz, f_min = 1e-5 Hz: 0.01 … 1.6 Hz (fs/10), segments of 2^18 samples (bin 61 µHz).
  std::uint64_t task = 100;
  for (const Case& c : cases) {
    const double worst = worst_asd_error(c, 16.0, std::size_t{1} << 18, 1e-2, 1.6, task++);
    std::cout << c.name << ": worst band ASD error " << 100.0 * worst << " % (0.01–1.6 Hz, fs = 16 Hz)\n";
  }
}
