#pragma once
// LS and Tikhonov estimators of the 24 TTL coefficients (paper Methods: Parameter Estimation):
//   Ĉ(λ) = (AᵀA + 3NλI)⁻¹ AᵀS,
// with A the stacked (3N × 24) filtered regressors and S the stacked filtered readout. The sign is
// the corrected one (docs/physics-model.md "Paper errata": A = −(ν0/c)·TDI[α̇^dws], so S_TTL ≈ A·C
// and Ĉ = +C).
//
// Numerics: A is column-equilibrated (A_s = A·D⁻¹, unit-norm columns) and factorised once by
// column-pivoting Householder QR, A_s·P = Q·R. Every readout is reduced to q = Q₁ᵀS (24 numbers),
// since ‖S − A c‖² = ‖q − R Pᵀ D c‖² + const; then
//   λ = 0: c = D⁻¹ P R⁻¹ q (triangular solve, never forming AᵀA),
//   λ > 0: min ‖q − R Pᵀ y‖² + 3Nλ‖D⁻¹y‖², y = D c, by QR of the 48 × 24 stacked system.
// Both are 24-dimensional, so many coefficient sets, λ values and estimators cost microseconds
// once the readout model S(C) = S_0 + A_true·C is projected (ReadoutModel).
#include <Eigen/Dense>
#include <cstddef>
#include <memory>

#include "inference/coefficients.hpp"

namespace ttlsim::inference {

// λ̄_opt of the paper (Results: Inference Results): 1.64e-16 Hz²rad²/mm² = 1.64e-10 Hz²rad²/m².
inline constexpr double lambda_bar_paper = 1.64e-10;  // [Hz²·rad²/m²]
inline constexpr double dws_noise_nominal = 0.2e-9;   // [rad/√Hz] reference of Eq. reg-heur-lam

// AᵀA (symmetric rank update).
Eigen::MatrixXd gram_of(const Eigen::MatrixXd& a);

// A readout reduced by the factorisation: q = Q₁ᵀS (R's row order) and AᵀS.
struct Projected {
  Eigen::VectorXd q;
  Eigen::VectorXd ats;
};

class LinearModel {
 public:
  // a: 3N × 24, finite, 3N ≥ 24; throws InputError otherwise.
  explicit LinearModel(const Eigen::MatrixXd& a);
  // The same, factorising a's storage in place (no second 3N × 24 matrix).
  explicit LinearModel(Eigen::MatrixXd&& a);
  ~LinearModel();
  LinearModel(LinearModel&&) noexcept;
  LinearModel& operator=(LinearModel&&) noexcept;

  std::size_t rows() const;               // 3N
  const Eigen::MatrixXd& gram() const;    // AᵀA
  double condition() const;               // 2-norm condition number of A
  double condition_equilibrated() const;  // of A·D⁻¹ (what the QR solve works with)
  Eigen::Index rank() const;              // numerical rank found by the pivoted QR

  // Frees the 3N × 24 Householder vectors once every readout is projected: project() and
  // project_columns() then throw std::logic_error; solving, rank and conditions stay.
  void release_projection();

  Projected project(const Eigen::VectorXd& s) const;
  // Q₁ᵀX and AᵀX of the columns of x (3N × m), as 24 × m matrices.
  std::pair<Eigen::MatrixXd, Eigen::MatrixXd> project_columns(Eigen::MatrixXd x) const;

  // Ĉ(λ) from a projected readout (λ ≥ 0 [Hz²·rad²/m²], InputError otherwise).
  Coefficients solve(const Projected& s, double lambda = 0.0) const;
  // The same from the normal equations (AᵀA + 3NλI)c = AᵀS by LDLT: a comparison solver only.
  Coefficients solve_normal(const Projected& s, double lambda = 0.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// S(C) = S_0 + A_true·C after TDI and filtering (TTL does not feed back into the dynamics):
// projected once, a new coefficient set costs a 24 × 24 product.
class ReadoutModel {
 public:
  // s0: filtered readout without TTL (3N); a_true: filtered regressors of the true rates (3N × 24).
  ReadoutModel(const LinearModel& m, const Eigen::VectorXd& s0, Eigen::MatrixXd a_true);
  // A readout with its TTL already inside (no split).
  ReadoutModel(const LinearModel& m, const Eigen::VectorXd& s);
  Projected at(const Coefficients& c) const;

 private:
  Projected s0_;
  Eigen::MatrixXd q_true_, at_true_;  // Q₁ᵀA_true, AᵀA_true (empty without split)
};

// Eq. reg-heur-lam with the errata: λ = max(n_dws/0.2 nrad/√Hz, 1/8)·λ̄_opt (n_dws ≥ 0 [rad/√Hz]).
double heuristic_lambda(double n_dws_asd, double lambda_bar = lambda_bar_paper);

// λ minimising RMS(Ĉ(λ) − C_true): uses the TRUE coefficients, for studies only (uses_truth).
// Searches log λ on [lo, hi] (a grid, then golden-section refinement) and also λ = 0; lo = hi = 0
// picks the bounds [1e-12, 1e2]·tr(AᵀA)/(3N·24) (the mean squared regressor sample).
struct OptimalLambda {
  double lambda = 0.0;
  double rms = 0.0;
  bool uses_truth = true;
};
OptimalLambda optimal_lambda(const LinearModel& m, const Projected& s, const Coefficients& c_true,
                             double lo = 0.0, double hi = 0.0);

}  // namespace ttlsim::inference
