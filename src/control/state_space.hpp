#pragma once
// Discrete linear time-invariant block x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]
// (paper Methods: Control and Actuation: "modeled with matrices in a state-space representation").
// MIMO with dynamic sizes; a block with zero states is a pure gain D.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace ttlsim::control {

// y = M·u (or y += M·u) over the nonzero entries of M only, with the rounding of Eigen's dense
// column-major matrix-vector kernel: row i is accumulated as ((0 + M_i0 u_0) + M_i1 u_1) + … in
// column order and then stored as 0 + sum (assign) or y_i + sum (add). A zero entry adds ±0 (finite u) to
// the partial sum, which leaves every nonzero sum unchanged, so the result has the same bits as
// the dense product (the loops of params/lisa.toml have 204 nonzero entries of 990, in the
// attitude loop 66 of 285).
class SparseRows {
 public:
  SparseRows() = default;
  explicit SparseRows(const Eigen::MatrixXd& m);
  Eigen::Index rows() const { return static_cast<Eigen::Index>(start_.size()) - 1; }
  Eigen::Index cols() const { return cols_; }
  void assign(const double* u, double* y) const;
  void add(const double* u, double* y) const;

 private:
  double row(std::size_t i, const double* u) const {
    double c = 0.0;
    for (std::size_t k = start_[i]; k < start_[i + 1]; ++k) c += value_[k] * u[col_[k]];
    return c;
  }
  Eigen::Index cols_ = 0;
  std::vector<std::size_t> start_{0}, col_;
  std::vector<double> value_;
};

class StateSpace {
 public:
  StateSpace() = default;
  // Throws std::invalid_argument when the shapes are inconsistent.
  StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D);

  // Pure gain y = D u.
  static StateSpace gain(const Eigen::MatrixXd& D);
  // y[k] = u[k-1] on n channels (one-sample delay).
  static StateSpace delay(Eigen::Index n);

  Eigen::Index n_states() const { return A_.rows(); }
  Eigen::Index n_inputs() const { return D_.cols(); }
  Eigen::Index n_outputs() const { return D_.rows(); }

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::MatrixXd& D() const { return D_; }
  const Eigen::VectorXd& state() const { return x_; }
  void set_state(const Eigen::VectorXd& x);
  void reset() { x_.setZero(); }

  // One sample: returns y[k] and advances the state to x[k+1].
  Eigen::VectorXd step(const Eigen::VectorXd& u);
  // Same without allocation; y must have n_outputs() rows.
  void step(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> y);

  // Transfer matrix H(z) = C (zI − A)⁻¹ B + D at a complex z.
  Eigen::MatrixXcd response(std::complex<double> z) const;
  // H(exp(j 2π f / fs)).
  Eigen::MatrixXcd frequency_response(double f, double fs) const;

 private:
  Eigen::MatrixXd A_, B_, C_, D_;
  SparseRows S_;                // [[A, B], [C, D]]: one product per step
  Eigen::VectorXd x_, xu_, r_;  // state, stacked (x, u), stacked (x_next, y)
};

// y = second(first(u)).
StateSpace series(const StateSpace& first, const StateSpace& second);
// y = a(u) + b(u) (same input, outputs summed).
StateSpace parallel(const StateSpace& a, const StateSpace& b);
// Independent blocks side by side: inputs and outputs stacked.
StateSpace append(const StateSpace& a, const StateSpace& b);

}  // namespace ttlsim::control
