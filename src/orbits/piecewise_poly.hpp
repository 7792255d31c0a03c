#pragma once
// Piecewise polynomials for interpolating sampled orbits. Piece k covers [t_k, t_{k+1}] and is a
// polynomial in s = (t − t_k)/h_k; outside [t_0, t_n] the first/last piece is extrapolated (the
// callers bound how far). Builders:
//   hermite5: quintic Hermite from values, first and second derivatives at both ends (C²);
//   hermite3: cubic Hermite from values and first derivatives (C¹);
//   lagrange: the degree-(p−1) Lagrange polynomial through the p samples centred on each piece
//             (C⁰ at the samples; derivative jumps at the truncation-error level).
#include <cstddef>
#include <vector>

namespace ttlsim::orbits {

class PiecewisePoly {
 public:
  PiecewisePoly() = default;

  // Samples: t (n ≥ 2, strictly increasing), values[k * n_comp + c] (and derivatives alike).
  static PiecewisePoly hermite5(const std::vector<double>& t, const std::vector<double>& y,
                                const std::vector<double>& dy, const std::vector<double>& d2y,
                                std::size_t n_comp);
  static PiecewisePoly hermite3(const std::vector<double>& t, const std::vector<double>& y,
                                const std::vector<double>& dy, std::size_t n_comp);
  static PiecewisePoly lagrange(const std::vector<double>& t, const std::vector<double>& y,
                                std::size_t n_comp, std::size_t n_points);

  double t_first() const { return t_.front(); }
  double t_last() const { return t_.back(); }
  std::size_t n_comp() const { return n_comp_; }

  // Value and optional first/second time derivatives of components [c0, c0 + n) at t.
  void eval(double t, std::size_t c0, std::size_t n, double* y, double* dy = nullptr,
            double* d2y = nullptr) const;

 private:
  // The Hermite builders' common part: checks the samples, then fill(q, i0, i1, h) writes the
  // `order` coefficients q of the piece from sample i0 to sample i1, of length h.
  template <class Fill>
  static PiecewisePoly hermite(const std::vector<double>& t, std::size_t n_values, std::size_t n_comp,
                               std::size_t order, Fill fill);
  // Takes the sample times (strictly increasing, n ≥ 2) and prepares the piece search.
  void set_times(const std::vector<double>& t);
  // Index k of the piece holding t: the last k with t_k ≤ t, clamped to [0, n − 2].
  std::size_t piece(double t) const;
  template <int derivatives>
  void eval_pieces(double t, std::size_t c0, std::size_t n, double* y, double* dy, double* d2y) const;
  std::vector<double> t_;
  double pieces_per_second_ = 0.0;      // (n − 1)/(t_{n−1} − t_0): first guess of the piece index
  std::size_t n_comp_ = 0, order_ = 0;  // order = degree + 1
  std::vector<double> coef_;            // [(piece * n_comp + c) * order + power]
};

}  // namespace ttlsim::orbits
