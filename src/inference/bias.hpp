#pragma once
// Bias prediction of the LS estimator (paper App. C, Eqs. bias-general-rx/tx and the K, AC
// formulas). Inputs are variances σ²_α and normalised auto-correlations ρ_α^{kτ}, k = 2, 4, 6, 8,
//   ρ_α^{kτ} = (ω^α)ᵀ D_{kτ} ω^α / ((N − 1)σ²_α),
// of the filtered spacecraft jitters (Θ, H, Φ), MOSA jitters (η, φ) and DWS readout noises
// (n_η, n_φ), all as rates; τ is the mean light travel time. The spectral shapes are assumed equal
// across spacecraft and MOSAs (App. C), so the statistics of the 3 or 6 series are pooled.
// The formulas are implemented as printed; compare |K| with the paper
// (docs/physics-model.md, "Paper errata").
#include <array>
#include <span>
#include <vector>

#include "core/indexing.hpp"
#include "inference/coefficients.hpp"
#include "inference/filtering.hpp"
#include "tdi/delays.hpp"

namespace ttlsim::inference {

struct AcStats {
  double var = 0.0;                                       // σ² (mean removed, N − 1 normalisation)
  double rho2 = 0.0, rho4 = 0.0, rho6 = 0.0, rho8 = 0.0;  // ρ at 2τ, 4τ, 6τ, 8τ
};

// σ² and ρ^{kτ} of one series at fs; the delay kτ is a centred Lagrange fractional shift
// (order 31), ρ averaged over the samples where the delayed series is valid. InputError if the
// series is shorter than 8τ plus the stencil.
AcStats autocorrelation_stats(std::span<const double> x, double tau, double fs);
// Pooled statistics of series with a common shape: σ² = mean σ²_i, ρ = Σσ²_i ρ_i / Σσ²_i.
AcStats pooled(std::span<const AcStats> s);

// AC_{α,1…4} of App. C.
double ac1(const AcStats& s);
double ac2(const AcStats& s);
double ac3(const AcStats& s);
double ac4(const AcStats& s);

struct JitterStats {
  AcStats theta, h, phi_sc;  // spacecraft Θ, H, Φ rates
  AcStats eta, phi;          // MOSA η, φ rates
  AcStats n_eta, n_phi;      // DWS readout noise rates
};

struct BiasK {
  std::array<double, 4> eta{}, phi{};  // K_η1…K_η4, K_φ1…K_φ4
};
BiasK bias_k(const JitterStats& j);

// Predicted bias E[Ĉ] − C for coefficients c: Eqs. bias-general-rx/tx per spacecraft i with MOSAs
// ij, ik, from C^Rx_ij, C^Rx_ik, C^Tx_ij, C^Tx_ik, with the OVERALL SIGN REVERSED: with K as
// printed (positive ratios) the LS fits give bias = −(Eqs. bias-general-rx/tx), the usual
// attenuation of errors-in-variables LS towards 0 (test BiasMonteCarlo; the paper's sign follows
// its Ĉ = −(…)⁻¹(…) convention, docs/physics-model.md "Paper errata").
Coefficients predicted_bias(const BiasK& k, const Coefficients& c);
// RMS of the bias for equal coefficients (Results: Inference Results): √(8(K_η3² + K_φ3²))·|C_eq|.
double equal_bias_rms(const BiasK& k, double level);

// Series [rad/s] on the output grid, filtered and cropped like the fit data before the statistics
// (views: the series must outlive the struct).
struct JitterSeries {
  PerSc<std::span<const double>> theta, h, phi_sc;  // spacecraft jitter rates
  PerMosa<std::span<const double>> eta, phi;        // MOSA jitter rates
  PerMosa<std::span<const double>> n_eta, n_phi;    // DWS readout noise rates
};
JitterStats jitter_stats(const JitterSeries& j, const Filter& f, const Segment& s, double tau, double fs);

// τ: the mean of all light travel times [s].
double mean_delay(const tdi::Delays& d);

}  // namespace ttlsim::inference
