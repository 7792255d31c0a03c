#pragma once
// TDI intermediate variables ξ and η (PyTDI conventions; paper: Methods:
// TDI, the η̄_ij of Eq. def-tdi-operator). They remove the optical-bench (TMI − RFI) and the
// adjacent-laser (RFI) noise, leaving one laser per spacecraft in every η:
//   ξ_ij = ISI_ij + ½(RFI_ij − TMI_ij) + ½ Ḋ_ij(RFI_ji − TMI_ji)
//   left  ij ∈ {12, 23, 31}: η_ij = ξ_ij + ½ Ḋ_ij(RFI_ji − RFI_jk)
//   right ij ∈ {13, 21, 32}: η_ij = ξ_ij + ½(RFI_ik − RFI_ij)
// (k the third spacecraft; jk = adjacent(ji), ik = adjacent(ij)). All delays are Doppler delays.
#include <vector>

#include "core/indexing.hpp"
#include "tdi/combination.hpp"
#include "tdi/delays.hpp"

namespace ttlsim::tdi {

// Beatnote frequency fluctuations [Hz] of the six MOSAs on the delays' grid: inter-spacecraft
// (ISI), reference (RFI) and test-mass (TMI) interferometers, "other beam minus local beam".
struct Beatnotes {
  PerMosa<std::vector<double>> isi, rfi, tmi;
};

// Inputs of the ξ/η combinations: 0–5 ISI, 6–11 RFI, 12–17 TMI, each in link order.
enum class Beatnote : std::size_t { isi = 0, rfi = 1, tmi = 2 };
constexpr std::size_t beatnote_input(Beatnote b, Mosa m) {
  return n_mosa * static_cast<std::size_t>(b) + index(m);
}

// ξ_ij and η_ij as combinations of the 18 beatnote inputs.
Combination xi_combination(Mosa ij);
Combination eta_combination(Mosa ij);

// Six per-link series with the samples unaffected by edges.
struct LinkSeries {
  PerMosa<std::vector<double>> link;
  dsp::ValidRange valid;
};

// η_ij for all six links (ξ_ij with eta = false). An empty beatnote series counts as zero.
LinkSeries intermediate_variables(const Beatnotes& b, const Delays& d, const Options& opt = {},
                                  bool eta = true);

}  // namespace ttlsim::tdi
