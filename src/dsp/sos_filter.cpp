#include "dsp/sos_filter.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "core/page_advice.hpp"
#include "dsp/vector_lanes.hpp"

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
  std::vector<double> y(x.size());
  const std::span<const double> in[] = {x};
  const std::span<double> out[] = {y};
  sosfiltfilt(sos, in, 0, out);
  return y;
}

namespace {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // load4 is inlined: no v4 crosses an ABI boundary
// Four series in one v4 (dsp/vector_lanes.hpp; two SSE2 registers, not cloned). Lane q only ever
// combines values of series q, in the scalar order of run() above.
constexpr std::size_t filter_lanes = 4;

// The recursion of run() on m interleaved samples (x[t·filter_lanes + q]), forwards or backwards.
void run_lanes(const Sos& sos, std::vector<v4>& z, double* x, std::size_t m, bool backwards) {
  const std::size_t ns = sos.sections.size();
  for (std::size_t i = 0; i < m; ++i) {
    double* p = x + (backwards ? m - 1 - i : i) * filter_lanes;
    v4 cur = load4(p);
    for (std::size_t s = 0; s < ns; ++s) {
      const auto& c = sos.sections[s];
      const v4 out = c[0] * cur + z[2 * s];
      z[2 * s] = c[1] * cur - c[4] * out + z[2 * s + 1];
      z[2 * s + 1] = c[2] * cur - c[5] * out;
      cur = out;
    }
    store4(p, cur);
  }
}

// The state of set_steady_state(x0) for every lane's x0.
void steady_state(const std::vector<std::array<double, 2>>& zi, const double* x0, std::vector<v4>& z) {
  const v4 x = load4(x0);
  for (std::size_t s = 0; s < zi.size(); ++s) {
    z[2 * s] = zi[s][0] * x;
    z[2 * s + 1] = zi[s][1] * x;
  }
}
#pragma GCC diagnostic pop

}  // namespace

void sosfiltfilt(const Sos& sos, std::span<const std::span<const double>> x, std::size_t offset,
                 std::span<const std::span<double>> out) {
  validate(sos);
  if (x.size() != out.size())
    throw InputError("sosfiltfilt: " + std::to_string(x.size()) + " series but " +
                     std::to_string(out.size()) + " outputs");
  if (x.empty()) return;
  const std::size_t pad = sosfiltfilt_padlen(sos);
  const std::size_t n = x[0].size();
  if (n <= pad) {
    throw InputError("sosfiltfilt: signal has " + std::to_string(n) +
                     " samples, needs more than padlen = " + std::to_string(pad));
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].size() != n || offset + out[i].size() > n)
      throw InputError("sosfiltfilt: series " + std::to_string(i) + " has " + std::to_string(x[i].size()) +
                       " samples and " + std::to_string(out[i].size()) + " outputs from " +
                       std::to_string(offset) + ", series 0 has " + std::to_string(n));
  const std::vector<std::array<double, 2>> zi = sosfilt_zi(sos);
  const std::size_t m = n + 2 * pad;
  std::vector<double> ext;
  ext.reserve(m * filter_lanes);
  core::advise_huge_pages(ext.data(), m * filter_lanes * sizeof(double));
  ext.resize(m * filter_lanes);
  std::vector<v4> z(2 * sos.sections.size());
  for (std::size_t i0 = 0; i0 < x.size(); i0 += filter_lanes) {
    // Odd extension of each lane (the last series repeated in unused lanes).
    for (std::size_t q = 0; q < filter_lanes; ++q) {
      const std::span<const double> xs = x[std::min(i0 + q, x.size() - 1)];
      double* e = ext.data() + q;
      for (std::size_t i = 0; i < pad; ++i) e[i * filter_lanes] = 2.0 * xs[0] - xs[pad - i];
      for (std::size_t k = 0; k < n; ++k) e[(pad + k) * filter_lanes] = xs[k];
      for (std::size_t i = 0; i < pad; ++i) e[(pad + n + i) * filter_lanes] = 2.0 * xs[n - 1] - xs[n - 2 - i];
    }
    steady_state(zi, ext.data(), z);
    run_lanes(sos, z, ext.data(), m, false);
    steady_state(zi, ext.data() + (m - 1) * filter_lanes, z);
    run_lanes(sos, z, ext.data(), m, true);
    for (std::size_t q = 0; q < filter_lanes && i0 + q < x.size(); ++q) {
      const std::span<double> o = out[i0 + q];
      const double* e = ext.data() + (pad + offset) * filter_lanes + q;
      for (std::size_t k = 0; k < o.size(); ++k) o[k] = e[k * filter_lanes];
    }
  }
}

}  // namespace ttlsim::dsp
