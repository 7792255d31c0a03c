#pragma once
// Discrete linear time-invariant block x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]
// (paper Methods: Control and Actuation: "modeled with matrices in a state-space representation").
// MIMO with dynamic sizes; a block with zero states is a pure gain D.
#include <Eigen/Core>
#include <complex>

namespace ttlsim::control {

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
  Eigen::MatrixXd S_;           // [[A, B], [C, D]]: one product per step
  Eigen::VectorXd x_, xu_, r_;  // state, stacked (x, u), stacked (x_next, y)
};

// y = second(first(u)).
StateSpace series(const StateSpace& first, const StateSpace& second);
// y = a(u) + b(u) (same input, outputs summed).
StateSpace parallel(const StateSpace& a, const StateSpace& b);
// Independent blocks side by side: inputs and outputs stacked.
StateSpace append(const StateSpace& a, const StateSpace& b);

}  // namespace ttlsim::control
