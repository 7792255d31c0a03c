#include "core/shaped_noise.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ttlsim {

namespace {
constexpr double two_pi = 2.0 * constants::pi;
constexpr std::size_t chunk = 4096;  // samples per internal block (bounds the scratch memory)
}  // namespace

double PsdShape::psd(double f) const {
  const double f2 = f * f;
  return a_m4 / (f2 * f2) + a_m2 / f2 + a_0 + a_p2 * f2;
}

double PsdShape::asd(double f) const { return std::sqrt(psd(f)); }

PsdShape PsdShape::scaled(double factor) const {
  const double k = factor * factor;
  return {k * a_m4, k * a_m2, k * a_0, k * a_p2};
}

PsdShape PsdShape::operator+(const PsdShape& o) const {
  return {a_m4 + o.a_m4, a_m2 + o.a_m2, a_0 + o.a_0, a_p2 + o.a_p2};
}

PsdShape PsdShape::white(double asd) { return {0.0, 0.0, asd * asd, 0.0}; }

PsdShape PsdShape::laser(double asd, double f_knee) {
  const double a0 = asd * asd;
  return {a0 * std::pow(f_knee, 4), 0.0, a0, 0.0};
}

PsdShape PsdShape::displacement_frequency(double x_asd, double f_knee) {
  const double k = two_pi * constants::nu0 * x_asd / constants::c;
  const double ap2 = k * k;
  return {0.0, ap2 * std::pow(f_knee, 4), 0.0, ap2};
}

PsdShape PsdShape::oms_frequency(double x_asd, double f_knee) {
  return displacement_frequency(x_asd, f_knee);
}

PsdShape PsdShape::backlink_frequency(double x_asd, double f_knee) {
  return displacement_frequency(x_asd, f_knee);
}

PsdShape PsdShape::test_mass_velocity(double acc_asd, double f_knee, double f_break) {
  const double b = (acc_asd / two_pi) * (acc_asd / two_pi);
  const double fb4 = std::pow(f_break, 4);
  const double fk2 = f_knee * f_knee;
  return {b * fk2, b, b * fk2 / fb4, b / fb4};
}

PsdShape PsdShape::test_mass_frequency(double acc_asd, double f_knee, double f_break) {
  return test_mass_velocity(acc_asd, f_knee, f_break).scaled(constants::nu0 / constants::c);
}

ShapedNoise::ShapedNoise(const NoiseStream& stream, const PsdShape& shape, double fs, double f_min)
    : shape_(shape), fs_(fs), f_min_(f_min) {
  if (!(fs > 0.0) || !std::isfinite(fs)) {
    throw InputError("shaped noise: sampling rate fs = " + std::to_string(fs) + " Hz must be > 0");
  }
  if (!(f_min > 0.0) || !(f_min < fs / 2.0)) {
    throw InputError("shaped noise: f_min = " + std::to_string(f_min) +
                     " Hz must lie in (0, fs/2 = " + std::to_string(fs / 2.0) + " Hz)");
  }
  for (const double a : {shape.a_m4, shape.a_m2, shape.a_0, shape.a_p2}) {
    if (!(a >= 0.0) || !std::isfinite(a)) {
      throw InputError("shaped noise: PSD coefficient " + std::to_string(a) + " must be finite and >= 0");
    }
  }
  // ρ and 1 − ρ² from exp/expm1: ρ is within ~1e-6 of 1 for f_min = 1e-5 Hz at 16 Hz.
  const double a = two_pi * f_min / fs;
  rho_ = std::exp(-a);
  const double one_minus_rho2 = -std::expm1(-2.0 * a);
  const double half_fs = fs / 2.0;
  const double dt = 1.0 / fs;

  if (shape.a_0 > 0.0) white_ = Piece{stream.substream("white"), std::sqrt(shape.a_0 * half_fs)};
  if (shape.a_p2 > 0.0) {
    f2_ = Piece{stream.substream("f2"), std::sqrt(shape.a_p2 * half_fs)};
    f2_prev_ = f2_->sigma * f2_->stream.substream("init").gaussian();
  }
  if (shape.a_m2 > 0.0) {
    fm2_ = Piece{stream.substream("f-2"), two_pi * std::sqrt(shape.a_m2 * half_fs)};
    // Stationary AR(1): var x = (σ·dt)²/(1 − ρ²).
    fm2_x_ = fm2_->sigma * dt / std::sqrt(one_minus_rho2) * fm2_->stream.substream("init").gaussian();
  }
  if (shape.a_m4 > 0.0) {
    fm4_ = Piece{stream.substream("f-4"), two_pi * two_pi * std::sqrt(shape.a_m4 * half_fs)};
    // Stationary joint law of (v, x), v_n = ρv_{n−1} + σ·dt·w_n, x_n = ρx_{n−1} + dt·v_n:
    // var v = (σ·dt)²/(1 − ρ²), cov(v, x) = dt·var v/(1 − ρ²), var x = dt²·var v·(1 + ρ²)/(1 − ρ²)²;
    // x given v has standard deviation dt·√(var v)·ρ/(1 − ρ²).
    NoiseStream init = fm4_->stream.substream("init");
    const double sd_v = fm4_->sigma * dt / std::sqrt(one_minus_rho2);
    const double z1 = init.gaussian();
    const double z2 = init.gaussian();
    fm4_v_ = sd_v * z1;
    fm4_x_ = dt * sd_v / one_minus_rho2 * (z1 + rho_ * z2);
  }
  scratch_.resize(chunk);
}

double ShapedNoise::discrete_psd(double f) const {
  const double s = std::sin(constants::pi * f / fs_);
  const double g = fs_ / two_pi;
  const double d = g * g * ((1.0 - rho_) * (1.0 - rho_) + 4.0 * rho_ * s * s);
  const double fs_over_pi = fs_ / constants::pi;
  return shape_.a_m4 / (d * d) + shape_.a_m2 / d + shape_.a_0 + shape_.a_p2 * fs_over_pi * fs_over_pi * s * s;
}

void ShapedNoise::generate(std::span<double> out) {
  for (std::size_t i = 0; i < out.size(); i += chunk) {
    add_chunk(out.subspan(i, std::min(chunk, out.size() - i)));
  }
  position_ += out.size();
}

void ShapedNoise::add_chunk(std::span<double> out) {
  std::fill(out.begin(), out.end(), 0.0);
  const std::span<double> w(scratch_.data(), out.size());
  const double dt = 1.0 / fs_;
  if (white_) {
    white_->stream.gaussian(w);
    for (std::size_t n = 0; n < out.size(); ++n) out[n] += white_->sigma * w[n];
  }
  if (f2_) {
    f2_->stream.gaussian(w);
    const double g = fs_ / two_pi;
    for (std::size_t n = 0; n < out.size(); ++n) {
      const double u = f2_->sigma * w[n];
      out[n] += g * (u - f2_prev_);
      f2_prev_ = u;
    }
  }
  if (fm2_) {
    fm2_->stream.gaussian(w);
    for (std::size_t n = 0; n < out.size(); ++n) {
      fm2_x_ = rho_ * fm2_x_ + fm2_->sigma * dt * w[n];
      out[n] += fm2_x_;
    }
  }
  if (fm4_) {
    fm4_->stream.gaussian(w);
    for (std::size_t n = 0; n < out.size(); ++n) {
      fm4_v_ = rho_ * fm4_v_ + fm4_->sigma * dt * w[n];
      fm4_x_ = rho_ * fm4_x_ + dt * fm4_v_;
      out[n] += fm4_x_;
    }
  }
}

}  // namespace ttlsim
