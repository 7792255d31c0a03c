// App. C bias equations against actual LS fits. Spacecraft (Θ, H, Φ), MOSA (η, φ) jitter rates and
// DWS readout noise rates are white; the DWS rates follow Eqs. dws-approx-*-equal (φ_b = π/3):
//   left  MOSA: η^dws = η_1 + (√3/2)H − Θ/2 + n_η,   right MOSA: η^dws = η_2 + (√3/2)H + Θ/2 + n_η,
//   φ^dws = Φ + φ_i + n_φ;
// the TTL readout uses the same rates without noise. Arms are static, unequal and whole multiples of
// the sample time, so white series stay white through TDI and the cross terms App. C neglects
// (e.g. (Ḋ121 ω)ᵀ(Ḋ131 ω)) vanish; then every ρ = 0 and K is a ratio of variances. Finding: the
// fits give bias = −(Eqs. bias-general-rx/tx) entry by entry (attenuation towards 0), which
// predicted_bias implements; with the printed sign every entry would be off by twice its size.
// Tolerance: 10 % of the bias RMS (the scatter of one 120 000-sample fit is ~5 %).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "inference/bias.hpp"
#include "inference/diagnostics.hpp"
#include "inference/estimators.hpp"
#include "inference/filtering.hpp"
#include "inference/regressors.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using test::fs;

std::vector<double> white(std::size_t n, const std::string& name, double sigma) {
  NoiseStream s(NoiseKey{11, 12}, "test/bias-mc/" + name);
  std::vector<double> x(n);
  s.gaussian(x);
  for (double& v : x) v *= sigma;
  return x;
}

TEST(BiasMonteCarlo, PredictedBiasMatchesLsFits) {
  const std::size_t n = 120000;
  const double s_sc = 1.0, s_mosa = 0.5, s_n = 0.8;  // [nrad/s] (scale drops out of K)
  tdi::Delays d;
  d.fs = fs;
  const PerMosa<double> tau{{8.0, 8.5, 9.25, 8.0, 8.5, 9.25}};
  for (Mosa m : all_mosas) d.tau[m].assign(n, tau[m]), d.tau_dot[m].assign(n, 0.0);
  AngleRates truth, dws;
  for (int i = 1; i <= 3; ++i) {
    const std::string sc = std::to_string(i);
    const auto th = white(n, "theta" + sc, s_sc), h = white(n, "h" + sc, s_sc),
               ph = white(n, "phi" + sc, s_sc);
    for (std::size_t local : {0u, 1u}) {
      const Mosa m = mosa_on(i, local);
      const auto e = white(n, "eta_mosa" + std::string(name(m)), s_mosa);
      const auto p = white(n, "phi_mosa" + std::string(name(m)), s_mosa);
      const auto ne = white(n, "n_eta" + std::string(name(m)), s_n);
      const auto np = white(n, "n_phi" + std::string(name(m)), s_n);
      truth.eta[m].resize(n), truth.phi[m].resize(n), dws.eta[m].resize(n), dws.phi[m].resize(n);
      const double sign = local == 0 ? -0.5 : 0.5;
      for (std::size_t k = 0; k < n; ++k) {
        truth.eta[m][k] = 1e-9 * (e[k] + std::sqrt(3.0) / 2 * h[k] + sign * th[k]);
        truth.phi[m][k] = 1e-9 * (ph[k] + p[k]);
        dws.eta[m][k] = truth.eta[m][k] + 1e-9 * ne[k];
        dws.phi[m][k] = truth.phi[m][k] + 1e-9 * np[k];
      }
    }
  }
  const RegressorInputs in_dws(dws, d), in_true(truth, d);
  const tdi::MichelsonTdi tdi(d);
  std::vector<tdi::LinkInputs> extra;
  for (std::size_t k = 0; k < n_coeff; ++k) extra.push_back(in_true.column(k));
  const std::vector<tdi::Michelson> all = tdi_columns(tdi, in_dws, extra);
  FilterSpec none;
  none.margin = 0.0;
  const Segment seg = plan_segment(none, n, fs, 0.0, common_valid(all));
  const Filter identity(dsp::Sos{{{1, 0, 0, 1, 0, 0}}}, false);
  const LinearModel m(stack_columns(std::span<const tdi::Michelson>(all.data(), n_coeff), identity, seg));
  const ReadoutModel rm(
      m, Eigen::VectorXd::Zero(Eigen::Index(m.rows())),
      stack_columns(std::span<const tdi::Michelson>(all.data() + n_coeff, n_coeff), identity, seg));
  // White statistics: σ² of the rates as drawn, ρ = 0.
  auto w = [](double s) { return AcStats{s * s, 0, 0, 0, 0}; };
  const BiasK k = bias_k(JitterStats{w(s_sc), w(s_sc), w(s_sc), w(s_mosa), w(s_mosa), w(s_n), w(s_n)});
  std::cout << "K_eta = " << k.eta[0] << " " << k.eta[1] << " " << k.eta[2] << " " << k.eta[3]
            << "; K_phi = " << k.phi[0] << " " << k.phi[1] << " " << k.phi[2] << " " << k.phi[3] << "\n";
  for (const char* mode : {"equal", "random"}) {
    const Coefficients c = std::string(mode) == "equal"
                               ? equal_coefficients(23e-3)
                               : random_coefficients(23e-3, NoiseKey{1, 1}, "bias-mc");
    const Coefficients meas = difference(m.solve(rm.at(c)), c), pred = predicted_bias(k, c);
    double worst = 0;
    for (std::size_t q = 0; q < n_coeff; ++q) {
      worst = std::max(worst, std::abs(meas[q] - pred[q]));
      std::cout << mode << " " << coeff_name(q) << ": measured bias " << meas[q] << ", predicted " << pred[q]
                << "\n";
    }
    std::cout << mode << ": RMS measured " << rms(meas) << ", predicted " << rms(pred)
              << ", max |measured − predicted| " << worst << " m/rad\n";
    EXPECT_LE(worst, 0.1 * rms(pred)) << mode;
  }
}

}  // namespace
}  // namespace ttlsim::inference
