#include "orbits/piecewise_poly.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace ttlsim::orbits {
namespace {
void check_samples(const std::vector<double>& t, std::size_t n_values, std::size_t n_comp,
                   std::size_t min_n) {
  if (t.size() < min_n)
    throw InputError("orbit interpolation needs at least " + std::to_string(min_n) + " samples");
  if (n_values != t.size() * n_comp)
    throw Error("orbit interpolation: value array does not match the time array");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InputError("orbit samples are not strictly increasing in time at sample " + std::to_string(k));
}
}  // namespace

template <class Fill>
PiecewisePoly PiecewisePoly::hermite(const std::vector<double>& t, std::size_t n_values, std::size_t n_comp,
                                     std::size_t order, Fill fill) {
  check_samples(t, n_values, n_comp, 2);
  PiecewisePoly p;
  p.set_times(t);
  p.n_comp_ = n_comp;
  p.order_ = order;
  p.coef_.resize((t.size() - 1) * n_comp * order);
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    for (std::size_t c = 0; c < n_comp; ++c)
      fill(&p.coef_[(k * n_comp + c) * order], k * n_comp + c, (k + 1) * n_comp + c, t[k + 1] - t[k]);
  return p;
}

PiecewisePoly PiecewisePoly::hermite5(const std::vector<double>& t, const std::vector<double>& y,
                                      const std::vector<double>& dy, const std::vector<double>& d2y,
                                      std::size_t n_comp) {
  return hermite(t, y.size(), n_comp, 6, [&](double* q, std::size_t i0, std::size_t i1, double h) {
    const double dp = y[i1] - y[i0], v0 = dy[i0] * h, v1 = dy[i1] * h, a0 = d2y[i0] * h * h,
                 a1 = d2y[i1] * h * h;
    // p(s) = Σ q_m s^m with p, p', p'' matching (y, h·dy, h²·d2y) at s = 0 and s = 1.
    q[0] = y[i0];
    q[1] = v0;
    q[2] = 0.5 * a0;
    q[3] = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
    q[4] = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
    q[5] = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
  });
}

PiecewisePoly PiecewisePoly::hermite3(const std::vector<double>& t, const std::vector<double>& y,
                                      const std::vector<double>& dy, std::size_t n_comp) {
  return hermite(t, y.size(), n_comp, 4, [&](double* q, std::size_t i0, std::size_t i1, double h) {
    // p(s) = Σ q_m s^m with p, p' matching (y, h·dy) at s = 0 and s = 1.
    const double dp = y[i1] - y[i0], m0 = dy[i0] * h, m1 = dy[i1] * h;
    q[0] = y[i0];
    q[1] = m0;
    q[2] = 3.0 * dp - 2.0 * m0 - m1;
    q[3] = -2.0 * dp + m0 + m1;
  });
}

PiecewisePoly PiecewisePoly::lagrange(const std::vector<double>& t, const std::vector<double>& y,
                                      std::size_t n_comp, std::size_t n_points) {
  check_samples(t, y.size(), n_comp, n_points);
  if (n_points < 2) throw Error("Lagrange interpolation needs at least 2 points");
  PiecewisePoly p;
  p.set_times(t);
  p.n_comp_ = n_comp;
  p.order_ = n_points;
  p.coef_.assign((t.size() - 1) * n_comp * n_points, 0.0);
  std::vector<double> basis(n_points), s_nodes(n_points);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    // Stencil of n_points samples centred on piece k (n_points/2 on each side), shifted inside.
    const std::size_t half = n_points / 2;
    std::size_t first = k + 1 >= half ? k + 1 - half : 0;
    first = std::min(first, t.size() - n_points);
    const double h = t[k + 1] - t[k];
    for (std::size_t m = 0; m < n_points; ++m) s_nodes[m] = (t[first + m] - t[k]) / h;
    for (std::size_t m = 0; m < n_points; ++m) {
      // Monomial coefficients of L_m(s) = Π_{l≠m} (s − s_l)/(s_m − s_l).
      std::fill(basis.begin(), basis.end(), 0.0);
      basis[0] = 1.0;
      std::size_t deg = 0;
      for (std::size_t l = 0; l < n_points; ++l) {
        if (l == m) continue;
        const double inv = 1.0 / (s_nodes[m] - s_nodes[l]);
        for (std::size_t q = deg + 2; q-- > 0;) {  // q = deg + 1 … 0
          const double up = q > 0 ? basis[q - 1] : 0.0;
          basis[q] = (up - s_nodes[l] * basis[q]) * inv;
        }
        ++deg;
      }
      for (std::size_t c = 0; c < n_comp; ++c) {
        // Interpolate y − y_k (smaller numbers, less cancellation in the monomial form); add y_k back.
        const double dyv = y[(first + m) * n_comp + c] - y[k * n_comp + c];
        double* q = &p.coef_[(k * n_comp + c) * n_points];
        for (std::size_t d = 0; d < n_points; ++d) q[d] += dyv * basis[d];
      }
    }
    for (std::size_t c = 0; c < n_comp; ++c) p.coef_[(k * n_comp + c) * n_points] += y[k * n_comp + c];
  }
  return p;
}

void PiecewisePoly::set_times(const std::vector<double>& t) {
  t_ = t;
  pieces_per_second_ = static_cast<double>(t.size() - 1) / (t.back() - t.front());
}

std::size_t PiecewisePoly::piece(double t) const {
  // Orbit files are (nearly) uniformly sampled: guess the index from the mean spacing, then step
  // to the piece (the same index a binary search gives, in O(1) instead of O(log n) per call).
  const std::size_t last = t_.size() - 2;
  if (t < t_[1]) return 0;
  if (!(t < t_[last])) return last;  // also NaN, like upper_bound (every comparison false)
  // Here t_1 ≤ t < t_last: the piece lies in [1, last − 1].
  const double guess = (t - t_.front()) * pieces_per_second_;
  std::size_t k = std::clamp(static_cast<std::size_t>(guess), std::size_t{1}, last - 1);
  while (t < t_[k]) --k;
  while (!(t < t_[k + 1])) ++k;
  return k;
}

// Horner for p and its first `derivatives` derivatives together; each derivative only reads the
// lower ones, so leaving the higher ones out does not change those computed.
template <int derivatives>
void PiecewisePoly::eval_pieces(double t, std::size_t c0, std::size_t n, double* y, double* dy,
                                double* d2y) const {
  const std::size_t k = piece(t);
  const double h = t_[k + 1] - t_[k];
  const double s = (t - t_[k]) / h;
  for (std::size_t c = c0; c < c0 + n; ++c) {
    const double* q = &coef_[(k * n_comp_ + c) * order_];
    double p0 = q[order_ - 1], p1 = 0.0, p2 = 0.0;
    for (std::size_t d = order_ - 1; d-- > 0;) {
      if constexpr (derivatives >= 2) p2 = p2 * s + 2.0 * p1;
      if constexpr (derivatives >= 1) p1 = p1 * s + p0;
      p0 = p0 * s + q[d];
    }
    y[c - c0] = p0;
    if (derivatives >= 1 && dy) dy[c - c0] = p1 / h;
    if (derivatives >= 2) d2y[c - c0] = p2 / (h * h);
  }
}

void PiecewisePoly::eval(double t, std::size_t c0, std::size_t n, double* y, double* dy, double* d2y) const {
  if (d2y)
    eval_pieces<2>(t, c0, n, y, dy, d2y);
  else if (dy)
    eval_pieces<1>(t, c0, n, y, dy, nullptr);
  else
    eval_pieces<0>(t, c0, n, y, nullptr, nullptr);
}

}  // namespace ttlsim::orbits
