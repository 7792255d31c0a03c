#include "inference/diagnostics.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ttlsim::inference {

double rms(const Coefficients& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / double(n_coeff));
}

Coefficients difference(const Coefficients& a, const Coefficients& b) {
  Coefficients d;
  for (std::size_t k = 0; k < n_coeff; ++k) d[k] = a[k] - b[k];
  return d;
}

RmsSplit rms_error(const Coefficients& c_hat, const Coefficients& c_true, double level) {
  const Coefficients d = difference(c_hat, c_true);
  Coefficients de = d, dp = d;
  for (std::size_t k = 0; k < n_coeff; ++k) (coeff_id(k).angle == Angle::eta ? dp : de)[k] = 0.0;
  RmsSplit r{rms(d), rms(de), rms(dp), std::nullopt};
  if (level != 0.0) r.rms_rel = r.rms / std::abs(level);
  return r;
}

double sigma_inst(const Eigen::VectorXd& s0) {
  if (s0.size() < 2) throw InputError("sigma_inst: needs at least 2 samples");
  return std::sqrt((s0.array() - s0.mean()).square().sum() / double(s0.size() - 1));
}

Coefficients error_estimate(const LinearModel& m, double sigma, double a_heur) {
  if (!(sigma >= 0.0) || !(a_heur >= 0.0))
    throw InputError("error estimate: sigma_inst and A_heur must be >= 0");
  // diag((AᵀA)⁻¹) from an LDLT of the Gram matrix (a diagnostic: accuracy of cond(A)²·ε suffices).
  const Eigen::Index n = Eigen::Index(n_coeff);
  const Eigen::MatrixXd inv = m.gram().ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  Coefficients e;
  for (std::size_t k = 0; k < n_coeff; ++k)
    e[k] = a_heur * sigma * std::sqrt(std::max(inv(Eigen::Index(k), Eigen::Index(k)), 0.0));
  return e;
}

Eigen::MatrixXd dws_correlation(const RateViews& dws, const Filter& f, const Segment& s) {
  const Eigen::Index n = Eigen::Index(s.fit_size());
  Eigen::MatrixXd x(n, 12);
  std::vector<std::span<const double>> in;
  std::vector<std::span<double>> out;
  for (std::size_t k = 0; k < n_mosa; ++k) {
    in.insert(in.end(), {dws.eta[k], dws.phi[k]});
    out.insert(out.end(), {{x.col(Eigen::Index(k)).data(), std::size_t(n)},
                           {x.col(Eigen::Index(6 + k)).data(), std::size_t(n)}});
  }
  f.apply(in, s, out);
  x.rowwise() -= x.colwise().mean();
  const Eigen::MatrixXd cov = x.transpose() * x;
  const Eigen::VectorXd sd = cov.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < 12; ++j)
    if (!(sd(j) > 0.0))
      throw InputError("dws_correlation: channel " + std::to_string(j) + " is constant after filtering");
  return sd.cwiseInverse().asDiagonal() * cov * sd.cwiseInverse().asDiagonal();
}

SubtractionResidual::SubtractionResidual(std::span<const tdi::Michelson> cols, const Filter& f,
                                         const Segment& s)
    : SubtractionResidual(stack_columns(cols, f, s)) {}

SubtractionResidual::SubtractionResidual(Eigen::MatrixXd a_lp) : a_lp_(std::move(a_lp)) {
  if (a_lp_.cols() != Eigen::Index(n_coeff))
    throw InputError("subtraction residual: needs the 24 regressor columns");
  gram_ = gram_of(a_lp_);
}

Residual SubtractionResidual::operator()(const Coefficients& c_hat, const Coefficients& c_true) const {
  const Coefficients d = difference(c_true, c_hat);
  const Eigen::Map<const Eigen::VectorXd> dv(d.data(), Eigen::Index(n_coeff));
  Residual r;
  r.rms = std::sqrt(std::max(dv.dot(gram_ * dv), 0.0) / double(a_lp_.rows()));
  r.max = (a_lp_ * dv).cwiseAbs().maxCoeff();
  return r;
}

}  // namespace ttlsim::inference
