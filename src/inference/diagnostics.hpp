#pragma once
// Diagnostics of one estimate (paper Methods: Parameter Estimation, App. D, App. E, Results:
// Inference Results): RMS errors with the η/φ split, the error estimate, the correlation matrix
// of the DWS channels and the TTL subtraction residual.
#include <Eigen/Dense>
#include <optional>
#include <span>

#include "core/indexing.hpp"
#include "inference/coefficients.hpp"
#include "inference/estimators.hpp"
#include "inference/filtering.hpp"
#include "inference/regressors.hpp"

namespace ttlsim::inference {

// RMS(v) = sqrt(Σ v_i²/n), n = 24.
double rms(const Coefficients& v);
Coefficients difference(const Coefficients& a, const Coefficients& b);

// RMS of Ĉ − C over all 24 and with the other half zeroed (n = 24 kept, so rms² = rms_eta² +
// rms_phi²); rms_rel = rms/|level|, absent when the level is 0.
struct RmsSplit {
  double rms = 0.0, rms_eta = 0.0, rms_phi = 0.0;
  std::optional<double> rms_rel;
};
RmsSplit rms_error(const Coefficients& c_hat, const Coefficients& c_true, double level);

// σ_inst (App. D): standard deviation of the stacked filtered readout without TTL [Hz].
double sigma_inst(const Eigen::VectorXd& s0_filtered);
// σ_TTL = A_heur·σ_inst·sqrt(diag((AᵀA)⁻¹)) (Eq. ttl-coeff-err) [m/rad]; A from the model.
inline constexpr double a_heur_paper = 10.0;
Coefficients error_estimate(const LinearModel& m, double sigma_inst, double a_heur = a_heur_paper);

// Correlation matrix (App. E, Fig. ls-dws-correlations) of 12 channels ordered η12 … η32, φ12 … φ32:
// each series filtered with f and cropped to s, then Pearson correlation.
Eigen::MatrixXd dws_correlation(const RateViews& dws, const Filter& f, const Segment& s);

// TTL subtraction residual (Results: Fig. ttl-sub-simple): the difference between subtracting
// A_lp·Ĉ and A_lp·C from the readout, A_lp the DWS regressors after TDI and a low-pass (order 5
// zero-phase Butterworth at 70 mHz by default), on the fit segment: r = A_lp·(C − Ĉ) stacked over
// X, Y, Z. Its RMS comes from the 24 × 24 Gram matrix; its maximum needs one 3N × 24 product.
inline constexpr double residual_lowpass_hz = 70e-3;
inline constexpr int residual_lowpass_order = 5;
struct Residual {
  double rms = 0.0;  // [Hz]
  double max = 0.0;  // max |r| [Hz]
};
class SubtractionResidual {
 public:
  // cols: the 24 TDI regressor columns (unfiltered); s: the fit segment; f: the low-pass.
  SubtractionResidual(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s);
  // From the already low-passed, stacked columns A_lp (3N × 24).
  explicit SubtractionResidual(Eigen::MatrixXd a_lp);
  Residual operator()(const Coefficients& c_hat, const Coefficients& c_true) const;

 private:
  Eigen::MatrixXd a_lp_;
  Eigen::MatrixXd gram_;
};

}  // namespace ttlsim::inference
