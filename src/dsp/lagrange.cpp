#include "dsp/lagrange.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dsp/vector_lanes.hpp"

namespace ttlsim::dsp {

namespace {

// Barycentric constants c_j = 1/Π_{i≠j}(m_j − m_i) for the nodes m_j = j − (order−1)/2; the
// node spacing is 1, so Π_{i≠j}(j − i) = (−1)^(order−j)·j!·(order−j)!.
std::vector<double> node_constants(int order) {
  const auto m = static_cast<std::size_t>(order) + 1;
  std::vector<double> fact(m, 1.0);
  for (std::size_t j = 1; j < m; ++j) fact[j] = fact[j - 1] * static_cast<double>(j);
  std::vector<double> c(m);
  for (std::size_t j = 0; j < m; ++j) {
    const double sign = ((m - 1 - j) % 2 == 0) ? 1.0 : -1.0;
    c[j] = sign / (fact[j] * fact[m - 1 - j]);
  }
  return c;
}

// Weights w_j = c_j·Π_{i≠j}(μ − m_i) from prefix and suffix products (no division, so μ on a
// node is exact: the weights become a unit vector).
void weights_with(std::span<const double> c, int order, double mu, double* w) {
  const auto m = static_cast<std::size_t>(order) + 1;
  const double h = static_cast<double>((order - 1) / 2);
  double prefix = 1.0;
  for (std::size_t j = 0; j < m; ++j) {
    w[j] = prefix;
    prefix *= mu - (static_cast<double>(j) - h);
  }
  double suffix = 1.0;
  for (std::size_t j = m; j-- > 0;) {
    w[j] *= suffix * c[j];
    suffix *= mu - (static_cast<double>(j) - h);
  }
}

// Split fs·s into the integer floor and the fraction μ ∈ [0, 1).
void split(double samples, std::int64_t& whole, double& mu) {
  const double f = std::floor(samples);
  whole = static_cast<std::int64_t>(f);
  mu = samples - f;
  if (mu >= 1.0) {  // samples just below an integer can round up to it
    mu = 0.0;
    whole += 1;
  }
}

// The kernels below are cloned for AVX2 (dsp/vector_lanes.hpp): each lane only combines values of
// its own sample, in the scalar order, and -ffp-contract=off keeps the clone from fusing
// multiply-adds, so every clone gives the same bits.
constexpr std::size_t weight_chunk = 128;  // offsets per call of weights_kernel

// weights_with for nq ≤ weight_chunk offsets at once, transposed (w[j·stride + q]): the prefix
// products go into w, then each is multiplied by its suffix product and c_j.
TTLSIM_LANE_KERNEL void weights_kernel(const double* c, int order, const double* __restrict mu,
                                       std::size_t nq, double* __restrict w, std::size_t stride) {
  const auto m = static_cast<std::size_t>(order) + 1;
  const double h = static_cast<double>((order - 1) / 2);
  for (std::size_t q = 0; q < nq; ++q) w[q] = 1.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    const double node = static_cast<double>(j) - h;
    const double* wj = w + j * stride;
    double* wn = w + (j + 1) * stride;
    for (std::size_t q = 0; q < nq; ++q) wn[q] = wj[q] * (mu[q] - node);
  }
  double suffix[weight_chunk];
  for (std::size_t q = 0; q < nq; ++q) suffix[q] = 1.0;
  for (std::size_t j = m; j-- > 0;) {
    const double node = static_cast<double>(j) - h;
    double* wj = w + j * stride;
    for (std::size_t q = 0; q < nq; ++q) {
      wj[q] *= suffix[q] * c[j];
      suffix[q] *= mu[q] - node;
    }
  }
}
}  // namespace

ValidRange intersect(ValidRange a, ValidRange b) {
  ValidRange r{std::max(a.first, b.first), std::min(a.last, b.last)};
  if (r.last < r.first) r.last = r.first;
  return r;
}

void check_lagrange_order(int order) {
  if (order < 1 || order % 2 == 0)
    throw std::invalid_argument("Lagrange interpolation order must be odd and >= 1, got " +
                                std::to_string(order));
}

void lagrange_weights(int order, double mu, std::span<double> w) {
  check_lagrange_order(order);
  if (w.size() < static_cast<std::size_t>(order) + 1)
    throw std::invalid_argument("lagrange_weights: output span holds fewer than order+1 values");
  const auto c = node_constants(order);
  weights_with(c, order, mu, w.data());
}

void lagrange_weights_transposed(int order, std::span<const double> mu, std::span<double> w,
                                 std::size_t stride) {
  check_lagrange_order(order);
  const auto m = static_cast<std::size_t>(order) + 1;
  if (stride < mu.size() || w.size() < m * stride)
    throw std::invalid_argument("lagrange_weights_transposed: output span too small");
  const auto c = node_constants(order);
  for (std::size_t q0 = 0; q0 < mu.size(); q0 += weight_chunk)
    weights_kernel(c.data(), order, mu.data() + q0, std::min(weight_chunk, mu.size() - q0), w.data() + q0,
                   stride);
}

std::vector<double> lagrange_weights(int order, double mu) {
  std::vector<double> w(static_cast<std::size_t>(order < 1 ? 1 : order + 1));
  lagrange_weights(order, mu, w);
  return w;
}

namespace {

constexpr std::size_t block = weight_chunk;  // samples per weight block ((order+1)·block weights)
constexpr std::size_t lanes = 16;            // samples accumulated together in registers

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // load4 is inlined: no v4 crosses an ABI boundary
// y[kk] += f·g[kk]·Σ_j w[j·block + kk]·x[kk + j] for nb samples whose stencils start at x + kk
// (assign: y[kk] = 0 + …, the same bits as adding into a zeroed y, without reading y).
TTLSIM_LANE_KERNEL void kernel_contiguous(const double* w, std::size_t m, const double* x, const double* g,
                                          double f, bool assign, std::size_t nb, double* y) {
  std::size_t kk0 = 0;
  for (; kk0 + lanes <= nb; kk0 += lanes) {
    v4 a0 = {}, a1 = {}, a2 = {}, a3 = {};
    for (std::size_t j = 0; j < m; ++j) {
      const double* wj = w + j * block + kk0;
      const double* xj = x + kk0 + j;
      a0 += load4(wj) * load4(xj);
      a1 += load4(wj + 4) * load4(xj + 4);
      a2 += load4(wj + 8) * load4(xj + 8);
      a3 += load4(wj + 12) * load4(xj + 12);
    }
    const v4 acc[4] = {a0, a1, a2, a3};
    for (std::size_t r = 0; r < 4; ++r) {
      double* yr = y + kk0 + 4 * r;
      store4(yr, (assign ? v4{} : load4(yr)) + f * load4(g + kk0 + 4 * r) * acc[r]);
    }
  }
  for (; kk0 < nb; ++kk0) {
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) acc += w[j * block + kk0] * x[kk0 + j];
    y[kk0] = (assign ? 0.0 : y[kk0]) + f * g[kk0] * acc;
  }
}

// kernel_contiguous for four targets at once (stencils at x[i] + kk, factors f[i], outputs y[i]):
// each weight vector is loaded once for the four, and every sample takes the path it takes in
// kernel_contiguous (vector lanes for the first 16·⌊nb/16⌋ samples, the scalar loop after them),
// so the results are the same bits.
TTLSIM_LANE_KERNEL void kernel_contiguous4(const double* w, std::size_t m, const double* const* x,
                                           const double* g, const double* f, const bool* assign,
                                           std::size_t nb, double* const* y) {
  constexpr std::size_t t = 4, step = 8;
  const std::size_t vector_end = nb / lanes * lanes;
  std::size_t kk0 = 0;
  for (; kk0 < vector_end; kk0 += step) {
    v4 a[t][2] = {};
    for (std::size_t j = 0; j < m; ++j) {
      const v4 w0 = load4(w + j * block + kk0), w1 = load4(w + j * block + kk0 + 4);
      for (std::size_t i = 0; i < t; ++i) {
        a[i][0] += w0 * load4(x[i] + kk0 + j);
        a[i][1] += w1 * load4(x[i] + kk0 + j + 4);
      }
    }
    for (std::size_t i = 0; i < t; ++i)
      for (std::size_t r = 0; r < 2; ++r) {
        double* yr = y[i] + kk0 + 4 * r;
        store4(yr, (assign[i] ? v4{} : load4(yr)) + f[i] * load4(g + kk0 + 4 * r) * a[i][r]);
      }
  }
  for (std::size_t i = 0; i < t; ++i)
    for (std::size_t kk = kk0; kk < nb; ++kk) {
      double acc = 0.0;
      for (std::size_t j = 0; j < m; ++j) acc += w[j * block + kk] * x[i][kk + j];
      y[i][kk] = (assign[i] ? 0.0 : y[i][kk]) + f[i] * g[kk] * acc;
    }
}
#pragma GCC diagnostic pop

// The same for stencils starting at x + start[kk] (a block where the integer shift changes).
void kernel_general(const double* w, std::size_t m, const double* x, const std::int64_t* start,
                    const double* g, double f, bool assign, std::size_t nb, double* y) {
  for (std::size_t kk = 0; kk < nb; ++kk) {
    const double* xs = x + start[kk];
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) acc += w[j * block + kk] * xs[j];
    y[kk] = (assign ? 0.0 : y[kk]) + f * g[kk] * acc;
  }
}

// Stencil start and μ of sample k at position k + p (p = fs·s in samples).
inline void locate(std::size_t k, double p, std::int64_t h, std::int64_t& start, double& mu) {
  std::int64_t whole = 0;
  split(p, whole, mu);
  start = static_cast<std::int64_t>(k) + whole - h;
}

// Shared block loop; shift(k) gives s_k [s]; a constant shift computes its weights once.
template <class ShiftOf>
void accumulate_impl(std::size_t n, double fs, int order, bool constant, ShiftOf shift_of,
                     std::span<const ShiftTarget> targets, std::span<const double> gain, ValidRange range) {
  check_lagrange_order(order);
  if (!gain.empty() && gain.size() != n)
    throw std::invalid_argument("accumulate_shifted: gain has " + std::to_string(gain.size()) +
                                " samples, shift has " + std::to_string(n));
  range = intersect(range, {0, n});
  if (targets.empty() || range.empty()) return;
  const auto m = static_cast<std::size_t>(order) + 1;
  const std::int64_t h = (order - 1) / 2, last_start = static_cast<std::int64_t>(n) - 1 - order;
  const auto c = node_constants(order);
  std::vector<double> w(m * block), mu(block), ones(gain.empty() ? block : 0, 1.0);
  std::vector<std::int64_t> st(block);
  bool have_weights = false;
  for (std::size_t k0 = range.first; k0 < range.last; k0 += block) {
    const std::size_t nb = std::min(block, range.last - k0);
    bool contiguous = true;
    for (std::size_t kk = 0; kk < nb; ++kk) {
      locate(k0 + kk, fs * shift_of(k0 + kk), h, st[kk], mu[kk]);
      contiguous = contiguous && st[kk] == st[0] + static_cast<std::int64_t>(kk);
    }
    if (st[0] < 0 || st[nb - 1] > last_start ||
        !(contiguous ||
          std::all_of(st.begin(), st.begin() + nb, [&](auto v) { return v >= 0 && v <= last_start; })))
      throw std::out_of_range("accumulate_shifted: a stencil leaves the data (range outside shift_valid)");
    if (!constant || !have_weights) {  // a constant shift has the same weights in every block
      if (constant) std::fill(mu.begin(), mu.end(), mu[0]);
      weights_kernel(c.data(), order, mu.data(), constant ? block : nb, w.data(), block);
      have_weights = true;
    }
    const double* g = gain.empty() ? ones.data() : gain.data() + k0;
    std::size_t i = 0;
    if (contiguous)
      for (; i + 4 <= targets.size(); i += 4) {
        const double* x[4];
        double* y[4];
        double f[4];
        bool assign[4];
        for (std::size_t q = 0; q < 4; ++q) {
          x[q] = targets[i + q].x + st[0];
          y[q] = targets[i + q].y + k0;
          f[q] = targets[i + q].factor;
          assign[q] = targets[i + q].assign;
        }
        kernel_contiguous4(w.data(), m, x, g, f, assign, nb, y);
      }
    for (; i < targets.size(); ++i) {
      const ShiftTarget& t = targets[i];
      if (contiguous)
        kernel_contiguous(w.data(), m, t.x + st[0], g, t.factor, t.assign, nb, t.y + k0);
      else
        kernel_general(w.data(), m, t.x, st.data(), g, t.factor, t.assign, nb, t.y + k0);
    }
  }
}

}  // namespace

std::int64_t stencil_start(std::size_t k, double shift_seconds, double fs, int order) {
  std::int64_t start = 0;
  double mu = 0.0;
  locate(k, fs * shift_seconds, (order - 1) / 2, start, mu);
  return start;
}

ValidRange shift_valid(std::span<const double> shift_seconds, double fs, int order) {
  check_lagrange_order(order);
  const std::size_t n = shift_seconds.size();
  const std::int64_t h = (order - 1) / 2, last_start = static_cast<std::int64_t>(n) - 1 - order;
  ValidRange r;
  bool in_run = false;
  for (std::size_t k = 0; k < n; ++k) {
    std::int64_t start = 0;
    double mu = 0.0;
    locate(k, fs * shift_seconds[k], h, start, mu);
    const bool ok = start >= 0 && start <= last_start;
    if (ok && !in_run) {
      in_run = true;
      r.first = k;
    }
    if (!ok && in_run) {
      r.last = k;
      return r;
    }
  }
  if (in_run) r.last = n;
  return r;
}

void accumulate_shifted(std::span<const double> shift_seconds, double fs, int order,
                        std::span<const ShiftTarget> targets, std::span<const double> gain,
                        ValidRange range) {
  accumulate_impl(
      shift_seconds.size(), fs, order, false, [&](std::size_t k) { return shift_seconds[k]; }, targets, gain,
      range);
}

FractionalShift::FractionalShift(double fs, std::vector<double> shift_seconds, int order)
    : n_(shift_seconds.size()), fs_(fs), order_(order), shift_(std::move(shift_seconds)) {
  valid_ = shift_valid(shift_, fs_, order_);
}

FractionalShift::FractionalShift(std::size_t n, double fs, double shift_seconds, int order)
    : n_(n), fs_(fs), order_(order), shift_{shift_seconds} {
  check_lagrange_order(order);
  const std::int64_t h = (order - 1) / 2;
  std::int64_t start0 = 0;
  double mu = 0.0;
  locate(0, fs * shift_seconds, h, start0, mu);
  // Valid k: 0 ≤ k + start0 and k + start0 + order ≤ n − 1.
  const std::int64_t first = std::max<std::int64_t>(0, -start0);
  const std::int64_t last =
      std::min<std::int64_t>(static_cast<std::int64_t>(n), static_cast<std::int64_t>(n) - order - start0);
  if (last > first) valid_ = {static_cast<std::size_t>(first), static_cast<std::size_t>(last)};
}

std::int64_t FractionalShift::start(std::size_t k) const {
  std::int64_t s = 0;
  double mu = 0.0;
  locate(k, fs_ * shift_[constant() ? 0 : k], (order_ - 1) / 2, s, mu);
  return s;
}

double FractionalShift::mu(std::size_t k) const {
  std::int64_t s = 0;
  double mu = 0.0;
  locate(k, fs_ * shift_[constant() ? 0 : k], (order_ - 1) / 2, s, mu);
  return mu;
}

void FractionalShift::accumulate(std::span<const ShiftTarget> targets, std::span<const double> gain,
                                 ValidRange range) const {
  const bool c = constant();
  accumulate_impl(
      n_, fs_, order_, c, [&](std::size_t k) { return shift_[c ? 0 : k]; }, targets, gain,
      intersect(range, valid_));
}

std::vector<double> FractionalShift::apply(std::span<const double> x) const {
  if (x.size() != n_)
    throw std::invalid_argument("FractionalShift::apply: series has " + std::to_string(x.size()) +
                                " samples, shift was prepared for " + std::to_string(n_));
  std::vector<double> y(n_, 0.0);
  const ShiftTarget t{x.data(), y.data(), 1.0};
  accumulate(std::span<const ShiftTarget>(&t, 1), {}, valid_);
  return y;
}

Shifted shift(std::span<const double> x, double fs, std::span<const double> shift_seconds, int order) {
  if (shift_seconds.size() != x.size())
    throw std::invalid_argument("shift: " + std::to_string(shift_seconds.size()) + " shifts for " +
                                std::to_string(x.size()) + " samples");
  const FractionalShift s(fs, std::vector<double>(shift_seconds.begin(), shift_seconds.end()), order);
  return {s.apply(x), s.valid()};
}

Shifted shift(std::span<const double> x, double fs, double shift_seconds, int order) {
  const FractionalShift s(x.size(), fs, shift_seconds, order);
  return {s.apply(x), s.valid()};
}

}  // namespace ttlsim::dsp
