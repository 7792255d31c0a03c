#pragma once
// Analytic response of Michelson X, Y, Z to η_link = e^{iωt} for constant delays, derived from
// Eq. def-tdi-operator (for constant delays the operators commute). With i the variable's
// spacecraft (X: 1, Y: 2, Z: 3), j = i+1, k = i+2 (cyclic), Ā = e^{−iω(τ_ij+τ_ji)},
// B̄ = e^{−iω(τ_ik+τ_ki)}:
//   1 − D_iji − D_ijiki + D_ikijiji = (1 − Ā)(1 − ĀB̄)  acting on η_ik + D_ik η_ki,
//   1 − D_iki − D_ikiji + D_ijikiki = (1 − B̄)(1 − ĀB̄)  acting on −(η_ij + D_ij η_ji).
#include <complex>

#include "core/indexing.hpp"

namespace ttlsim::tdi::testing {

inline std::complex<double> michelson_response(int var, Mosa link, const PerMosa<double>& tau, double omega) {
  using cplx = std::complex<double>;
  const int i = var + 1, j = i % 3 + 1, k = j % 3 + 1;
  auto D = [&](int a, int b) { return std::exp(cplx(0, -omega * tau[mosa_of(a, b)])); };
  const cplx A = D(i, j) * D(j, i), B = D(i, k) * D(k, i);
  const cplx pk = (1.0 - A) * (1.0 - A * B), pj = (1.0 - B) * (1.0 - A * B);
  if (link == mosa_of(i, k)) return pk;
  if (link == mosa_of(k, i)) return pk * D(i, k);
  if (link == mosa_of(i, j)) return -pj;
  if (link == mosa_of(j, i)) return -pj * D(i, j);
  return 0.0;
}

}  // namespace ttlsim::tdi::testing
