#include "dsp/sos_filter.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace ttlsim::dsp {
namespace {

void validate(const Sos& sos) {
  if (sos.sections.empty()) throw InputError("sos filter: no sections, need at least one");
  for (std::size_t i = 0; i < sos.sections.size(); ++i) {
    if (sos.sections[i][3] != 1.0) {
      throw InputError("sos filter: section " + std::to_string(i) + " has a0 = " +
                       std::to_string(sos.sections[i][3]) + ", must be 1 (normalised, as in scipy)");
    }
  }
}

// Direct form II transposed, the operation order of scipy's _sosfilt.
void run(const Sos& sos, std::vector<std::array<double, 2>>& zi, std::span<double> x) {
  const std::size_t ns = sos.sections.size();
  for (double& v : x) {
    double cur = v;
    for (std::size_t s = 0; s < ns; ++s) {
      const auto& c = sos.sections[s];
      const double out = c[0] * cur + zi[s][0];
      zi[s][0] = c[1] * cur - c[4] * out + zi[s][1];
      zi[s][1] = c[2] * cur - c[5] * out;
      cur = out;
    }
    v = cur;
  }
}

}  // namespace

SosFilter::SosFilter(Sos sos) : sos_(std::move(sos)) {
  validate(sos_);
  state_.assign(sos_.sections.size(), {0.0, 0.0});
}

void SosFilter::process(std::span<double> inout) { run(sos_, state_, inout); }

void SosFilter::set_steady_state(double x0) {
  state_ = sosfilt_zi(sos_);
  for (auto& z : state_) {
    z[0] *= x0;
    z[1] *= x0;
  }
}

void SosFilter::reset() { state_.assign(sos_.sections.size(), {0.0, 0.0}); }

std::vector<double> sosfilt(const Sos& sos, std::span<const double> x) {
  std::vector<double> y(x.begin(), x.end());
  SosFilter f(sos);
  f.process(y);
  return y;
}

std::vector<std::array<double, 2>> sosfilt_zi(const Sos& sos) {
  validate(sos);
  std::vector<std::array<double, 2>> zi(sos.sections.size());
  double scale = 1.0;
  for (std::size_t s = 0; s < sos.sections.size(); ++s) {
    const auto& c = sos.sections[s];
    // scipy lfilter_zi for a biquad: solve (I - companion(a)^T) zi = b[1:] - a[1:] b0.
    const double B0 = c[1] - c[4] * c[0];
    const double B1 = c[2] - c[5] * c[0];
    const double z0 = (B0 + B1) / (1.0 + c[4] + c[5]);
    zi[s] = {scale * z0, scale * (B1 - c[5] * z0)};
    // Steady-state gain H(1) of this section scales the input seen by the next one.
    scale *= (c[0] + c[1] + c[2]) / (c[3] + c[4] + c[5]);
  }
  return zi;
}

std::size_t sosfiltfilt_padlen(const Sos& sos) {
  std::size_t zb = 0, za = 0;
  for (const auto& c : sos.sections) {
    zb += c[2] == 0.0;
    za += c[5] == 0.0;
  }
  return 3 * (2 * sos.sections.size() + 1 - std::min(zb, za));
}

std::vector<double> sosfiltfilt(const Sos& sos, std::span<const double> x) {
  validate(sos);
  const std::size_t pad = sosfiltfilt_padlen(sos);
  const std::size_t n = x.size();
  if (n <= pad) {
    throw InputError("sosfiltfilt: signal has " + std::to_string(n) +
                     " samples, needs more than padlen = " + std::to_string(pad));
  }
  // Odd extension: 2 x[0] - x[pad..1], x, 2 x[n-1] - x[n-2..n-1-pad].
  std::vector<double> ext(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) ext[i] = 2.0 * x[0] - x[pad - i];
  std::copy(x.begin(), x.end(), ext.begin() + static_cast<std::ptrdiff_t>(pad));
  for (std::size_t i = 0; i < pad; ++i) ext[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];

  SosFilter f(sos);
  f.set_steady_state(ext.front());
  f.process(ext);
  std::reverse(ext.begin(), ext.end());
  f.set_steady_state(ext.front());
  f.process(ext);
  std::reverse(ext.begin(), ext.end());
  return std::vector<double>(ext.begin() + static_cast<std::ptrdiff_t>(pad),
                             ext.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

}  // namespace ttlsim::dsp
