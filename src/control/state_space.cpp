#include "control/state_space.hpp"

#include <Eigen/LU>
#include <stdexcept>
#include <string>

namespace ttlsim::control {

namespace {
std::string shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}
}  // namespace

SparseRows::SparseRows(const Eigen::MatrixXd& m) : cols_(m.cols()) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m(i, j) != 0.0) {
        col_.push_back(static_cast<std::size_t>(j));
        value_.push_back(m(i, j));
      }
    start_.push_back(col_.size());
  }
}

void SparseRows::assign(const double* u, double* y) const {
  for (std::size_t i = 0; i + 1 < start_.size(); ++i) y[i] = 0.0 + row(i, u);
}

void SparseRows::add(const double* u, double* y) const {
  for (std::size_t i = 0; i + 1 < start_.size(); ++i) y[i] += row(i, u);
}

StateSpace::StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D)
    : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)), D_(std::move(D)) {
  const Eigen::Index n = A_.rows();
  if (A_.cols() != n || B_.rows() != n || C_.cols() != n || C_.rows() != D_.rows() || B_.cols() != D_.cols())
    throw std::invalid_argument("StateSpace: inconsistent shapes A " + shape(A_) + ", B " + shape(B_) +
                                ", C " + shape(C_) + ", D " + shape(D_));
  x_ = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd s(n + D_.rows(), n + D_.cols());
  s << A_, B_, C_, D_;
  S_ = SparseRows(s);
  xu_ = Eigen::VectorXd::Zero(n + D_.cols());
  r_ = Eigen::VectorXd::Zero(n + D_.rows());
}

StateSpace StateSpace::gain(const Eigen::MatrixXd& D) {
  return StateSpace(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, D.cols()), Eigen::MatrixXd(D.rows(), 0), D);
}

StateSpace StateSpace::delay(Eigen::Index n) {
  return StateSpace(Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Identity(n, n),
                    Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(n, n));
}

void StateSpace::set_state(const Eigen::VectorXd& x) {
  if (x.size() != n_states())
    throw std::invalid_argument("StateSpace::set_state: " + std::to_string(x.size()) + " values for " +
                                std::to_string(n_states()) + " states");
  x_ = x;
}

Eigen::VectorXd StateSpace::step(const Eigen::VectorXd& u) {
  Eigen::VectorXd y(n_outputs());
  step(u, y);
  return y;
}

void StateSpace::step(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> y) {
  if (u.size() != n_inputs() || y.size() != n_outputs())
    throw std::invalid_argument("StateSpace::step: input " + std::to_string(u.size()) + "/" +
                                std::to_string(n_inputs()) + ", output " + std::to_string(y.size()) + "/" +
                                std::to_string(n_outputs()));
  const Eigen::Index n = n_states();
  xu_.head(n) = x_;
  xu_.tail(u.size()) = u;
  S_.assign(xu_.data(), r_.data());
  x_ = r_.head(n);
  y = r_.tail(y.size());
}

Eigen::MatrixXcd StateSpace::response(std::complex<double> z) const {
  Eigen::MatrixXcd H = D_.cast<std::complex<double>>();
  if (n_states() == 0) return H;
  Eigen::MatrixXcd M = -A_.cast<std::complex<double>>();
  M.diagonal().array() += z;
  H += C_.cast<std::complex<double>>() * M.partialPivLu().solve(B_.cast<std::complex<double>>());
  return H;
}

Eigen::MatrixXcd StateSpace::frequency_response(double f, double fs) const {
  constexpr double two_pi = 6.283185307179586476925;
  return response(std::polar(1.0, two_pi * f / fs));
}

StateSpace series(const StateSpace& s1, const StateSpace& s2) {
  if (s2.n_inputs() != s1.n_outputs())
    throw std::invalid_argument("series: " + std::to_string(s1.n_outputs()) + " outputs into " +
                                std::to_string(s2.n_inputs()) + " inputs");
  const Eigen::Index n1 = s1.n_states(), n2 = s2.n_states();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  A.topLeftCorner(n1, n1) = s1.A();
  A.bottomLeftCorner(n2, n1) = s2.B() * s1.C();
  A.bottomRightCorner(n2, n2) = s2.A();
  Eigen::MatrixXd B(n1 + n2, s1.n_inputs());
  B << s1.B(), s2.B() * s1.D();
  Eigen::MatrixXd C(s2.n_outputs(), n1 + n2);
  C << s2.D() * s1.C(), s2.C();
  return StateSpace(A, B, C, s2.D() * s1.D());
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
  if (a.n_inputs() != b.n_inputs() || a.n_outputs() != b.n_outputs())
    throw std::invalid_argument("parallel: blocks differ in input or output count");
  const Eigen::Index na = a.n_states(), nb = b.n_states();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(na + nb, na + nb);
  A.topLeftCorner(na, na) = a.A();
  A.bottomRightCorner(nb, nb) = b.A();
  Eigen::MatrixXd B(na + nb, a.n_inputs());
  B << a.B(), b.B();
  Eigen::MatrixXd C(a.n_outputs(), na + nb);
  C << a.C(), b.C();
  return StateSpace(A, B, C, a.D() + b.D());
}

StateSpace append(const StateSpace& a, const StateSpace& b) {
  const Eigen::Index na = a.n_states(), nb = b.n_states();
  const Eigen::Index ma = a.n_inputs(), mb = b.n_inputs(), pa = a.n_outputs(), pb = b.n_outputs();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(na + nb, na + nb);
  A.topLeftCorner(na, na) = a.A();
  A.bottomRightCorner(nb, nb) = b.A();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(na + nb, ma + mb);
  B.topLeftCorner(na, ma) = a.B();
  B.bottomRightCorner(nb, mb) = b.B();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(pa + pb, na + nb);
  C.topLeftCorner(pa, na) = a.C();
  C.bottomRightCorner(pb, nb) = b.C();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(pa + pb, ma + mb);
  D.topLeftCorner(pa, ma) = a.D();
  D.bottomRightCorner(pb, mb) = b.D();
  return StateSpace(A, B, C, D);
}

}  // namespace ttlsim::control
