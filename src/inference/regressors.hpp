#pragma once
// TTL regressors and the TTL readout term (paper Methods: TTL, with the sign convention of
// docs/physics-model.md "Paper errata": A = −(ν0/c)·TDI[α̇], so that S_TTL ≈ A·C).
//
// Column k of A (24 columns, layout of coefficients.hpp) is TDI of one per-link input:
//   Rx, MOSA ij:  −(ν0/c)·α̇_ij          in link ij,
//   Tx, MOSA ji:  −(ν0/c)·Ḋ_ij α̇_ji     in link ij  (Ḋ the Doppler delay of tdi/delays.hpp),
// and the per-link TTL readout of Methods: TTL is the same inputs weighted by C:
//   S_TTL^ij = −(ν0/c)(C^Rx_ijφ φ̇_ij + C^Rx_ijη η̇_ij + C^Tx_jiφ Ḋ_ij φ̇_ji + C^Tx_jiη Ḋ_ij η̇_ji).
#include <array>
#include <span>
#include <vector>

#include "core/indexing.hpp"
#include "dsp/lagrange.hpp"
#include "inference/coefficients.hpp"
#include "tdi/delays.hpp"
#include "tdi/intermediary.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::inference {

// Per-MOSA angle rates [rad/s] on the delays' grid (4 Hz output): the DWS rates with readout
// noise (for the regressors), or the total MOSA rates without it (for the TTL term). Every
// sample must be valid.
struct AngleRates {
  PerMosa<std::vector<double>> eta, phi;
};
// The same rates as non-owning views (e.g. of the simulation's channels, which are not copied);
// the viewed series must outlive the view.
struct RateViews {
  PerMosa<std::span<const double>> eta, phi;
  RateViews() = default;
  RateViews(const AngleRates& r);  // NOLINT(google-explicit-constructor): views of r's series
};

// The 24 per-link regressor inputs, scaled by −ν0/c, built once (12 Doppler delays).
class RegressorInputs {
 public:
  // Throws InputError unless all twelve series have the delays' length.
  RegressorInputs(const RateViews& rates, const tdi::Delays& d, const tdi::Options& opt = {});

  std::size_t size() const { return n_; }
  // The single non-zero link input of column k (in link link_of(coeff_id(k))) [Hz·rad/m].
  std::span<const double> series(std::size_t k) const { return series_[k]; }
  dsp::ValidRange valid(std::size_t k) const { return valid_[k]; }
  // Column k as TDI input: series(k) in its link, every other link empty (zero).
  tdi::LinkInputs column(std::size_t k) const;

 private:
  std::size_t n_;
  std::array<std::vector<double>, n_coeff> series_;
  std::array<dsp::ValidRange, n_coeff> valid_;
};

// X, Y, Z of the 24 columns followed by those of `extra` (e.g. the readout), all in ONE
// evaluate() call so every chain's Lagrange weights are computed once. Result size 24 + extra.
// The series of `recycled` (an earlier evaluation's outputs) are reused for the outputs.
std::vector<tdi::Michelson> tdi_columns(const tdi::MichelsonTdi& tdi, const RegressorInputs& in,
                                        std::span<const tdi::LinkInputs> extra = {},
                                        std::vector<tdi::Michelson> recycled = {});

// Per-link TTL readout term S_TTL^ij [Hz] for coefficients c from the given (true) rates.
tdi::LinkSeries ttl_readout(const RegressorInputs& true_rates, const Coefficients& c);

}  // namespace ttlsim::inference
