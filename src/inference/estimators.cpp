#include "inference/estimators.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "inference/diagnostics.hpp"

namespace ttlsim::inference {

Eigen::MatrixXd gram_of(const Eigen::MatrixXd& a) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(a.cols(), a.cols());
  g.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());
  g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
  return g;
}

struct LinearModel::Impl {
  Eigen::Index rows = 0;
  Eigen::VectorXd d;  // column norms of A
  Eigen::MatrixXd gram;
  Eigen::MatrixXd qr_storage;  // A·D⁻¹, factorised in place (Householder vectors and R)
  std::optional<Eigen::ColPivHouseholderQR<Eigen::Ref<Eigen::MatrixXd>>> qr;  // none once released
  Eigen::PermutationMatrix<Eigen::Dynamic> p;
  Eigen::Index rank = 0;
  Eigen::MatrixXd r;   // R (24 × 24, upper triangular)
  Eigen::MatrixXd rp;  // R·Pᵀ
  double cond = 0.0, cond_eq = 0.0;
};

LinearModel::LinearModel(const Eigen::MatrixXd& a) : LinearModel(Eigen::MatrixXd(a)) {}

LinearModel::LinearModel(Eigen::MatrixXd&& a) : impl_(std::make_unique<Impl>()) {
  const Eigen::Index n = Eigen::Index(n_coeff);
  if (a.cols() != n || a.rows() < n)
    throw InputError("inference: regressor matrix must be 3N x 24 with 3N >= 24, got " +
                     std::to_string(a.rows()) + " x " + std::to_string(a.cols()));
  if (!a.allFinite()) throw InputError("inference: regressor matrix has non-finite values");
  Impl& m = *impl_;
  m.rows = a.rows();
  m.d = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(m.d(j) > 0.0))
      throw InputError("inference: regressor column " + coeff_name(std::size_t(j)) + " is zero");
  m.gram = gram_of(a);
  m.qr_storage = std::move(a);
  const Eigen::VectorXd d_inv = m.d.cwiseInverse();
  for (Eigen::Index j = 0; j < n; ++j) m.qr_storage.col(j) *= d_inv(j);  // A·D⁻¹ in place
  m.qr.emplace(m.qr_storage);
  m.p = m.qr->colsPermutation();
  m.rank = m.qr->rank();
  m.r = m.qr->matrixR().topLeftCorner(n, n).triangularView<Eigen::Upper>();
  m.rp = m.r * m.p.transpose();
  const Eigen::VectorXd sv_eq = Eigen::JacobiSVD<Eigen::MatrixXd>(m.r).singularValues();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m.rp * m.d.asDiagonal()).singularValues();
  const double inf = std::numeric_limits<double>::infinity();
  m.cond_eq = sv_eq(n - 1) > 0.0 ? sv_eq(0) / sv_eq(n - 1) : inf;
  m.cond = sv(n - 1) > 0.0 ? sv(0) / sv(n - 1) : inf;
}

void LinearModel::release_projection() {
  impl_->qr.reset();
  impl_->qr_storage = Eigen::MatrixXd();
}

namespace {
void check_projectable(const std::optional<Eigen::ColPivHouseholderQR<Eigen::Ref<Eigen::MatrixXd>>>& qr) {
  if (!qr) throw std::logic_error("inference: the model's Householder vectors were released");
}
}  // namespace

LinearModel::~LinearModel() = default;
LinearModel::LinearModel(LinearModel&&) noexcept = default;
LinearModel& LinearModel::operator=(LinearModel&&) noexcept = default;

std::size_t LinearModel::rows() const { return std::size_t(impl_->rows); }
const Eigen::MatrixXd& LinearModel::gram() const { return impl_->gram; }
double LinearModel::condition() const { return impl_->cond; }
double LinearModel::condition_equilibrated() const { return impl_->cond_eq; }
Eigen::Index LinearModel::rank() const { return impl_->rank; }

Projected LinearModel::project(const Eigen::VectorXd& s) const {
  const Impl& m = *impl_;
  if (s.size() != m.rows)
    throw InputError("inference: readout has " + std::to_string(s.size()) + " samples, regressors " +
                     std::to_string(m.rows));
  if (!s.allFinite()) throw InputError("inference: readout has non-finite values");
  check_projectable(m.qr);
  Eigen::VectorXd qs = s;
  qs.applyOnTheLeft(m.qr->householderQ().transpose());
  Projected p;
  p.q = qs.head(Eigen::Index(n_coeff));
  // Aᵀs = D·P·Rᵀ·q since A = Q₁·R·Pᵀ·D: exact for the part of s that A sees.
  p.ats = m.d.asDiagonal() * (m.rp.transpose() * p.q);
  return p;
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> LinearModel::project_columns(Eigen::MatrixXd x) const {
  const Impl& m = *impl_;
  if (x.rows() != m.rows) throw InputError("inference: matrix rows differ from the regressors'");
  if (!x.allFinite()) throw InputError("inference: matrix has non-finite values");
  check_projectable(m.qr);
  x.applyOnTheLeft(m.qr->householderQ().transpose());
  Eigen::MatrixXd q = x.topRows(Eigen::Index(n_coeff));
  Eigen::MatrixXd at = m.d.asDiagonal() * (m.rp.transpose() * q);
  return {std::move(q), std::move(at)};
}

namespace {
void check_lambda(double lambda) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw InputError("inference: lambda must be finite and >= 0 Hz^2 rad^2/m^2, got " +
                     std::to_string(lambda));
}
Coefficients to_coefficients(const Eigen::VectorXd& v) {
  Coefficients c;
  for (std::size_t k = 0; k < n_coeff; ++k) c[k] = v(Eigen::Index(k));
  return c;
}
}  // namespace

Coefficients LinearModel::solve(const Projected& s, double lambda) const {
  check_lambda(lambda);
  const Impl& m = *impl_;
  const Eigen::Index n = Eigen::Index(n_coeff);
  if (lambda == 0.0) {
    const Eigen::Index r = m.rank;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    z.head(r) = m.r.topLeftCorner(r, r).triangularView<Eigen::Upper>().solve(s.q.head(r));
    const Eigen::VectorXd y = m.p * z;
    return to_coefficients(y.cwiseQuotient(m.d));
  }
  Eigen::MatrixXd b(2 * n, n);
  b.topRows(n) = m.rp;
  b.bottomRows(n) = (std::sqrt(double(m.rows) * lambda) * m.d.cwiseInverse()).asDiagonal();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
  rhs.head(n) = s.q;
  const Eigen::VectorXd y = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(b).solve(rhs);
  return to_coefficients(y.cwiseQuotient(m.d));
}

Coefficients LinearModel::solve_normal(const Projected& s, double lambda) const {
  check_lambda(lambda);
  const Impl& m = *impl_;
  Eigen::MatrixXd n = m.gram;
  n.diagonal().array() += double(m.rows) * lambda;
  return to_coefficients(n.ldlt().solve(s.ats));
}

ReadoutModel::ReadoutModel(const LinearModel& m, const Eigen::VectorXd& s0, Eigen::MatrixXd a_true)
    : s0_(m.project(s0)) {
  if (a_true.cols() != Eigen::Index(n_coeff)) throw InputError("inference: A_true must have 24 columns");
  std::tie(q_true_, at_true_) = m.project_columns(std::move(a_true));
}

ReadoutModel::ReadoutModel(const LinearModel& m, const Eigen::VectorXd& s) : s0_(m.project(s)) {}

Projected ReadoutModel::at(const Coefficients& c) const {
  if (q_true_.size() == 0) return s0_;
  const Eigen::Map<const Eigen::VectorXd> cv(c.data(), Eigen::Index(n_coeff));
  return {s0_.q + q_true_ * cv, s0_.ats + at_true_ * cv};
}

double heuristic_lambda(double n_dws_asd, double lambda_bar) {
  if (!(n_dws_asd >= 0.0) || !std::isfinite(n_dws_asd))
    throw InputError("dws_noise: must be finite and >= 0 rad/sqrt(Hz), got " + std::to_string(n_dws_asd));
  if (!(lambda_bar >= 0.0) || !std::isfinite(lambda_bar))
    throw InputError("lambda_bar: must be finite and >= 0 Hz^2 rad^2/m^2");
  return std::max(n_dws_asd / dws_noise_nominal, 0.125) * lambda_bar;
}

OptimalLambda optimal_lambda(const LinearModel& m, const Projected& s, const Coefficients& c_true, double lo,
                             double hi) {
  if (lo == 0.0 && hi == 0.0) {
    const double ref = m.gram().trace() / (double(m.rows()) * double(n_coeff));
    lo = 1e-12 * ref;
    hi = 1e2 * ref;
  }
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi))
    throw InputError("optimal lambda: bounds must satisfy 0 < lo < hi");
  auto cost = [&](double log_l) { return rms(difference(m.solve(s, std::pow(10.0, log_l)), c_true)); };
  const double a = std::log10(lo), b = std::log10(hi);
  const int n_grid = 8 * int(std::ceil(b - a)) + 1;
  const double h = (b - a) / double(n_grid - 1);
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_grid; ++i) {
    const double c = cost(a + h * i);
    if (c < best_cost) best_cost = c, best = i;
  }
  // Golden-section search on the bracket around the best grid point.
  double x0 = a + h * std::max(best - 1, 0), x1 = a + h * std::min(best + 1, n_grid - 1);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double xa = x1 - g * (x1 - x0), xb = x0 + g * (x1 - x0), fa = cost(xa), fb = cost(xb);
  for (int it = 0; it < 60 && x1 - x0 > 1e-6; ++it) {
    if (fa < fb) {
      x1 = xb, xb = xa, fb = fa, xa = x1 - g * (x1 - x0), fa = cost(xa);
    } else {
      x0 = xa, xa = xb, fa = fb, xb = x0 + g * (x1 - x0), fb = cost(xb);
    }
  }
  OptimalLambda r;
  const double xm = 0.5 * (x0 + x1), fm = cost(xm);
  r.lambda = std::pow(10.0, xm);
  r.rms = fm;
  if (best_cost < fm) r.lambda = std::pow(10.0, a + h * best), r.rms = best_cost;
  const double f0 = rms(difference(m.solve(s, 0.0), c_true));
  if (f0 < r.rms) r.lambda = 0.0, r.rms = f0;
  return r;
}

}  // namespace ttlsim::inference
