// Diagnostics: RMS split, σ_inst and the App. D error estimate (exact for orthogonal regressors
// and against the scatter of LS estimates under white noise), the 12 × 12 DWS correlation matrix,
// and the TTL subtraction residual against filtering the combined series directly.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/error.hpp"
#include "core/noise_stream.hpp"
#include "inference/diagnostics.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using test::fs;

TEST(Rms, SplitAndRelative) {
  Coefficients c = equal_coefficients(0.02), h = c;
  h[coeff_index("Rx12eta")] += 0.003;
  h[coeff_index("Tx31phi")] -= 0.004;
  const RmsSplit r = rms_error(h, c, 0.02);
  EXPECT_DOUBLE_EQ(r.rms, std::sqrt((9e-6 + 16e-6) / 24));
  EXPECT_DOUBLE_EQ(r.rms_eta, std::sqrt(9e-6 / 24));
  EXPECT_DOUBLE_EQ(r.rms_phi, std::sqrt(16e-6 / 24));
  EXPECT_NEAR(r.rms * r.rms, r.rms_eta * r.rms_eta + r.rms_phi * r.rms_phi, 1e-20);
  ASSERT_TRUE(r.rms_rel.has_value());
  EXPECT_DOUBLE_EQ(*r.rms_rel, r.rms / 0.02);
  EXPECT_FALSE(rms_error(h, c, 0.0).rms_rel.has_value());
}

TEST(ErrorEstimate, OrthogonalRegressorsAreExact) {
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(300, 24)).householderQ() *
      Eigen::MatrixXd::Identity(300, 24);
  Eigen::VectorXd d(24);
  for (int j = 0; j < 24; ++j) d(j) = 1.0 + j;
  const LinearModel m(q * d.asDiagonal());
  const Coefficients e = error_estimate(m, 2e-6, 10.0);
  for (int j = 0; j < 24; ++j) EXPECT_NEAR(e[std::size_t(j)], 10.0 * 2e-6 / d(j), 1e-12 * 2e-5 / d(j));
  Eigen::VectorXd s(4);
  s << 1, 2, 3, 4;
  EXPECT_DOUBLE_EQ(sigma_inst(s), std::sqrt(5.0 / 3.0));
}

// Eq. ttl-coeff-err with A_heur = 1 is the LS standard deviation for white noise of σ_inst.
TEST(ErrorEstimate, MatchesScatterOfLsEstimatesUnderWhiteNoise) {
  const Eigen::Index n = 600;
  NoiseStream g(NoiseKey{1, 2}, "test/diagnostics/design");
  Eigen::MatrixXd a(n, 24);
  for (Eigen::Index j = 0; j < 24; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = g.gaussian() + (j > 0 && j % 3 == 0 ? 0.5 * a(i, 0) : 0.0);
  const LinearModel m(a);
  const double sigma = 0.3;
  const Coefficients e = error_estimate(m, sigma, 1.0);
  const int draws = 400;
  Coefficients sum{}, sum2{};
  NoiseStream w(NoiseKey{1, 2}, "test/diagnostics/noise");
  for (int r = 0; r < draws; ++r) {
    Eigen::VectorXd s(n);
    for (Eigen::Index i = 0; i < n; ++i) s(i) = sigma * w.gaussian();
    const Coefficients c = m.solve(m.project(s));
    for (std::size_t k = 0; k < 24; ++k) sum[k] += c[k], sum2[k] += c[k] * c[k];
  }
  for (std::size_t k = 0; k < 24; ++k) {
    const double sd = std::sqrt(sum2[k] / draws - sum[k] * sum[k] / draws / draws);
    EXPECT_NEAR(sd / e[k], 1.0, 0.15) << coeff_name(k);
  }
}

TEST(DwsCorrelation, KnownCorrelation) {
  const std::size_t n = 40000;
  const double rho = 0.6;
  AngleRates r = test::random_rates(n, 1e-9);
  const std::vector<double> v = test::band_limited(n, "corr/v", 1e-9);
  for (std::size_t k = 0; k < n; ++k)
    r.phi[Mosa::m12][k] = rho * r.eta[Mosa::m12][k] + std::sqrt(1 - rho * rho) * v[k];
  r.phi[Mosa::m13] = r.phi[Mosa::m12];
  for (double& x : r.phi[Mosa::m13]) x *= -2.0;
  const Segment s = plan_segment(FilterSpec{}, n, fs, 0.0, {0, n});
  const Eigen::MatrixXd c = dws_correlation(r, band_pass(FilterSpec{}, fs), s);
  ASSERT_EQ(c.rows(), 12);
  EXPECT_LE((c - c.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(c(i, i), 1.0, 1e-12);
  EXPECT_NEAR(c(0, 6), rho, 0.05);    // η12–φ12
  EXPECT_NEAR(c(6, 7), -1.0, 1e-12);  // φ12–φ13 = −2φ12
  EXPECT_NEAR(c(2, 9), 0.0, 0.05);    // independent channels
}

// r = A_lp·(C − Ĉ) from the precomputed Gram matrix and low-passed columns against low-passing the
// combined TDI series Σ_k (C − Ĉ)_k·column_k directly (the filter is linear).
TEST(SubtractionResidual, MatchesDirectFiltering) {
  const std::size_t n = 16000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const RegressorInputs in(test::random_rates(n, 1e-9), d);
  const std::vector<tdi::Michelson> cols = tdi_columns(tdi::MichelsonTdi(d), in);
  const Segment s = plan_segment(FilterSpec{}, n, fs, 0.0, common_valid(cols));
  const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, fs, true);
  const SubtractionResidual res(cols, lp, s);
  Coefficients c = equal_coefficients(23e-3), h = c;
  for (std::size_t k = 0; k < 24; ++k) h[k] += 1e-3 * std::sin(double(k));
  const Residual r = res(h, c);
  tdi::Michelson comb{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                      0, n};
  for (std::size_t k = 0; k < 24; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const double w = c[k] - h[k];
      comb.x[i] += w * cols[k].x[i], comb.y[i] += w * cols[k].y[i], comb.z[i] += w * cols[k].z[i];
    }
  const Eigen::VectorXd direct = stack(comb, lp, s);
  const double rms_direct = std::sqrt(direct.squaredNorm() / double(direct.size()));
  std::cout << "subtraction residual: RMS " << r.rms << " Hz (direct " << rms_direct << "), max " << r.max
            << " Hz\n";
  EXPECT_NEAR(r.rms, rms_direct, 1e-10 * rms_direct);
  EXPECT_NEAR(r.max, direct.cwiseAbs().maxCoeff(), 1e-10 * r.max);
  EXPECT_EQ(res(c, c).rms, 0.0);
}

}  // namespace
}  // namespace ttlsim::inference
