#include "dsp/lagrange.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
  const std::size_t nq = mu.size();
  if (stride < nq || w.size() < m * stride)
    throw std::invalid_argument("lagrange_weights_transposed: output span too small");
  const auto c = node_constants(order);
  const double h = static_cast<double>((order - 1) / 2);
  // Same operations as weights_with, one offset per lane: prefix products into w, then suffix.
  for (std::size_t q = 0; q < nq; ++q) w[q] = 1.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    const double node = static_cast<double>(j) - h;
    const double* wj = w.data() + j * stride;
    double* wn = w.data() + (j + 1) * stride;
    for (std::size_t q = 0; q < nq; ++q) wn[q] = wj[q] * (mu[q] - node);
  }
  std::vector<double> suffix(nq, 1.0);
  for (std::size_t j = m; j-- > 0;) {
    const double node = static_cast<double>(j) - h;
    double* wj = w.data() + j * stride;
    for (std::size_t q = 0; q < nq; ++q) {
      wj[q] *= suffix[q] * c[j];
      suffix[q] *= mu[q] - node;
    }
  }
}

std::vector<double> lagrange_weights(int order, double mu) {
  std::vector<double> w(static_cast<std::size_t>(order < 1 ? 1 : order + 1));
  lagrange_weights(order, mu, w);
  return w;
}

FractionalShift::FractionalShift(std::size_t n, double fs, std::span<const double> shift_seconds, int order)
    : n_(n), order_(order), constant_(false), start_(n), mu_(n) {
  check_lagrange_order(order);
  if (shift_seconds.size() != n)
    throw std::invalid_argument("FractionalShift: " + std::to_string(shift_seconds.size()) + " shifts for " +
                                std::to_string(n) + " samples");
  const std::int64_t h = (order - 1) / 2;
  const auto last_start = static_cast<std::int64_t>(n) - 1 - order;  // stencil must end ≤ n−1
  bool in_run = false, run_done = false;
  for (std::size_t k = 0; k < n; ++k) {
    std::int64_t whole = 0;
    split(fs * shift_seconds[k], whole, mu_[k]);
    start_[k] = static_cast<std::int64_t>(k) + whole - h;
    const bool ok = start_[k] >= 0 && start_[k] <= last_start;
    if (ok && !in_run && !run_done) {
      in_run = true;
      valid_.first = k;
    }
    if (!ok && in_run) {
      in_run = false;
      run_done = true;
      valid_.last = k;
    }
  }
  if (in_run) valid_.last = n;
}

FractionalShift::FractionalShift(std::size_t n, double fs, double shift_seconds, int order)
    : n_(n), order_(order), constant_(true), start_(1), mu_(1) {
  check_lagrange_order(order);
  const std::int64_t h = (order - 1) / 2;
  std::int64_t whole = 0;
  split(fs * shift_seconds, whole, mu_[0]);
  start_[0] = whole - h;
  // Valid k: 0 ≤ k + start_0 and k + start_0 + order ≤ n − 1.
  const std::int64_t first = std::max<std::int64_t>(0, -start_[0]);
  const std::int64_t last =
      std::min<std::int64_t>(static_cast<std::int64_t>(n), static_cast<std::int64_t>(n) - order - start_[0]);
  if (last > first) valid_ = {static_cast<std::size_t>(first), static_cast<std::size_t>(last)};
}

void FractionalShift::weights(std::size_t k0, std::size_t k1, std::span<double> w) const {
  const auto m = static_cast<std::size_t>(order_) + 1;
  if (w.size() < (k1 - k0) * m) throw std::invalid_argument("FractionalShift::weights: span too small");
  const auto c = node_constants(order_);
  for (std::size_t k = k0; k < k1; ++k) weights_with(c, order_, mu(k), w.data() + (k - k0) * m);
}

std::vector<double> FractionalShift::apply(std::span<const double> x) const {
  if (x.size() != n_)
    throw std::invalid_argument("FractionalShift::apply: series has " + std::to_string(x.size()) +
                                " samples, shift was prepared for " + std::to_string(n_));
  std::vector<double> y(n_, 0.0);
  const auto m = static_cast<std::size_t>(order_) + 1;
  if (constant_) {
    const auto w = lagrange_weights(order_, mu_[0]);
    for (std::size_t k = valid_.first; k < valid_.last; ++k) {
      const double* xs = x.data() + start(k);
      double acc = 0.0;
      for (std::size_t j = 0; j < m; ++j) acc += w[j] * xs[j];
      y[k] = acc;
    }
    return y;
  }
  constexpr std::size_t block = 256;
  std::vector<double> w(block * m);
  for (std::size_t k0 = valid_.first; k0 < valid_.last; k0 += block) {
    const std::size_t k1 = std::min(k0 + block, valid_.last);
    weights(k0, k1, w);
    for (std::size_t k = k0; k < k1; ++k) {
      const double* xs = x.data() + start(k);
      const double* wk = w.data() + (k - k0) * m;
      double acc = 0.0;
      for (std::size_t j = 0; j < m; ++j) acc += wk[j] * xs[j];
      y[k] = acc;
    }
  }
  return y;
}

Shifted shift(std::span<const double> x, double fs, std::span<const double> shift_seconds, int order) {
  const FractionalShift s(x.size(), fs, shift_seconds, order);
  return {s.apply(x), s.valid()};
}

Shifted shift(std::span<const double> x, double fs, double shift_seconds, int order) {
  const FractionalShift s(x.size(), fs, shift_seconds, order);
  return {s.apply(x), s.valid()};
}

}  // namespace ttlsim::dsp
