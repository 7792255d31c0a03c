// LS and Tikhonov estimators (paper Methods: Parameter Estimation) on synthetic data through the
// real regressor/TDI/filter path: the sign test Ĉ = +C, an ill-conditioned case (QR against the
// normal equations), Tikhonov limits, the X,Y,Z → A,E,T invariance and the reuse identity.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "core/error.hpp"
#include "inference/diagnostics.hpp"
#include "inference/estimators.hpp"
#include "inference/filtering.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using test::fs;

Coefficients test_coefficients() {
  Coefficients c;
  for (std::size_t k = 0; k < n_coeff; ++k) c[k] = 23e-3 * std::cos(1.7 * double(k) + 0.4);  // ±23 mm/rad
  return c;
}

// White per-link frequency noise standing in for the no-TTL readout (lasers cancel in TDI anyway).
tdi::LinkSeries link_noise(std::size_t n, double amp) {
  tdi::LinkSeries s;
  s.valid = {0, n};
  for (Mosa m : all_mosas)
    s.link[m] = test::band_limited(n, "noise/" + std::string(name(m)), amp, 5, 1e-3, 0.5);
  return s;
}

tdi::LinkSeries sum(const tdi::LinkSeries& a, const tdi::LinkSeries& b) {
  tdi::LinkSeries s = a;
  for (Mosa m : all_mosas)
    for (std::size_t k = 0; k < s.link[m].size(); ++k) s.link[m][k] += b.link[m][k];
  s.valid = dsp::intersect(a.valid, b.valid);
  return s;
}

// One synthetic "simulation": DWS rates = true rates + readout-like noise, a no-TTL readout S0, the
// readout with C baked in, all through one TDI call and the App. B band-pass with 1000 s margins.
struct Sim {
  Eigen::MatrixXd a, a_true, a_aet;
  Eigen::VectorXd s0, s_baked, s_baked_aet, s_clean;
  Coefficients c = test_coefficients();
};

// phi_mix ≥ 0: φ̇13 = φ̇12 + phi_mix·(an independent series) (0: the two φ of spacecraft 1 identical).
Sim make_setup(std::size_t n, double dws_noise, double link_noise_amp, double phi_mix = -1.0) {
  const tdi::Delays d = test::kepler_like_delays(n);
  AngleRates truth = test::random_rates(n, 1e-9);
  if (phi_mix >= 0)
    for (std::size_t k = 0; k < n; ++k)
      truth.phi[Mosa::m13][k] = truth.phi[Mosa::m12][k] + phi_mix * truth.phi[Mosa::m13][k];
  AngleRates dws = truth;
  if (dws_noise > 0)
    for (Mosa m : all_mosas) {
      const auto ne = test::band_limited(n, "dws/eta" + std::string(name(m)), dws_noise, 9, 1e-3, 0.5);
      const auto np = test::band_limited(n, "dws/phi" + std::string(name(m)), dws_noise, 9, 1e-3, 0.5);
      for (std::size_t k = 0; k < n; ++k) dws.eta[m][k] += ne[k], dws.phi[m][k] += np[k];
    }
  Sim st;
  const RegressorInputs in_dws(dws, d), in_true(truth, d);
  const tdi::LinkSeries noise = link_noise(n, link_noise_amp), ttl = ttl_readout(in_true, st.c);
  const tdi::LinkSeries baked = sum(noise, ttl);
  const tdi::MichelsonTdi tdi(d);
  const std::vector<tdi::LinkInputs> extra = {tdi::inputs_of(noise), tdi::inputs_of(baked),
                                              tdi::inputs_of(ttl)};
  std::vector<tdi::Michelson> all = tdi_columns(tdi, in_dws, extra);
  std::vector<tdi::Michelson> all_true = tdi_columns(tdi, in_true);
  all_true.insert(all_true.end(), all.begin(), all.end());
  const Segment seg = plan_segment(FilterSpec{}, n, fs, 0.0, common_valid(all_true));
  const Filter bp = band_pass(FilterSpec{}, fs);
  const std::span<const tdi::Michelson> cols(all.data(), n_coeff);
  st.a = stack_columns(cols, bp, seg);
  st.a_aet = stack_columns(cols, bp, seg, Basis::aet);
  st.a_true = stack_columns(std::span<const tdi::Michelson>(all_true.data(), n_coeff), bp, seg);
  st.s0 = stack(all[n_coeff], bp, seg);
  st.s_baked = stack(all[n_coeff + 1], bp, seg);
  st.s_baked_aet = stack(all[n_coeff + 1], bp, seg, Basis::aet);
  st.s_clean = stack(all[n_coeff + 2], bp, seg);
  return st;
}

// The sign test: noise-free readout S = A·C through the real TDI path, well-conditioned
// independent angle series, unequal drifting arms: Ĉ = +C.
TEST(Estimators, NoiseFreeRecoversPlusC) {
  const Sim st = make_setup(24000, 0.0, 0.0);
  const LinearModel m(st.a);
  const Coefficients c_hat = m.solve(m.project(st.s_clean));
  const double e = test::max_rel(c_hat, st.c);
  std::cout << "noise-free LS: max |Ĉ − C|/max|C| = " << e << ", cond(A) = " << m.condition()
            << ", cond(A D⁻¹) = " << m.condition_equilibrated() << ", 3N = " << m.rows() << "\n";
  EXPECT_LE(e, 1e-6);
  EXPECT_LT(m.condition_equilibrated(), 1e3);
  EXPECT_EQ(m.rank(), 24);
}

// φ̇12 = φ̇13 (the two φ channels of spacecraft 1 identical, as without DWS noise in App. E). Then
// C^Rx_12φ = C^Rx_13φ = −C^Tx_12φ = −C^Tx_13φ injects φ̇1 into the links exactly like the laser noise
// of spacecraft 1 (−p1 in η12, η13; Ḋ21 p1 in η21, Ḋ31 p1 in η31), which TDI cancels: A has the null
// vector v = (1, 1, −1, −1)/2 on those four entries. QR reports the huge condition number and its
// Ĉ − C lies along v; with a slightly perturbed φ̇13 (condition ~1e4) QR and the normal equations
// on the same matrix agree to the normal equations' accuracy cond²·ε.
TEST(Estimators, IllConditionedQrAgreesWithNormalEquations) {
  const Sim well = make_setup(24000, 0.0, 0.0);
  const LinearModel mw(well.a);
  {
    const Sim st = make_setup(24000, 0.0, 0.0, 0.0);
    const LinearModel m(st.a);
    const Coefficients d = difference(m.solve(m.project(st.s_clean)), st.c);
    Coefficients v{};
    v[coeff_index("Rx12phi")] = v[coeff_index("Rx13phi")] = 0.5;
    v[coeff_index("Tx12phi")] = v[coeff_index("Tx13phi")] = -0.5;
    double along = 0;
    for (std::size_t k = 0; k < n_coeff; ++k) along += d[k] * v[k];
    Coefficients perp;
    for (std::size_t k = 0; k < n_coeff; ++k) perp[k] = d[k] - along * v[k];
    std::cout << "identical φ on sc 1: cond(A D⁻¹) = " << m.condition_equilibrated() << " (well-conditioned "
              << mw.condition_equilibrated() << "), rank " << m.rank() << "; Ĉ − C along v: " << along
              << " m/rad, orthogonal part RMS " << rms(perp) << " m/rad\n";
    EXPECT_GT(m.condition_equilibrated(), 1e10);
    EXPECT_LE(rms(perp), 1e-9 * rms(st.c));
  }
  const Sim st = make_setup(24000, 0.0, 0.0, 1e-3);
  const LinearModel m(st.a);
  Projected p = m.project(st.s_clean);
  p.ats = st.a.transpose() * st.s_clean;  // Aᵀs formed directly for the normal equations
  const Coefficients qr = m.solve(p), ne = m.solve_normal(p);
  const double ce = m.condition_equilibrated();
  std::cout << "nearly identical φ on sc 1: cond(A D⁻¹) = " << ce << ", cond(A) = " << m.condition()
            << "; |QR − normal|/max = " << test::max_rel(qr, ne)
            << ", |Ĉ_QR − C|/max = " << test::max_rel(qr, st.c)
            << ", |Ĉ_normal − C|/max = " << test::max_rel(ne, st.c) << "\n";
  EXPECT_GT(ce, 1e3);
  EXPECT_LE(test::max_rel(qr, ne), std::max(1e-14 * ce * ce, 1e-12));
  EXPECT_LE(test::max_rel(qr, st.c), 1e-14 * ce);
}

TEST(Estimators, TikhonovLimits) {
  const Sim st = make_setup(16000, 0.05e-9, 3e-6);
  const LinearModel m(st.a);
  const Projected p = m.project(st.s_baked);
  const Coefficients ls = m.solve(p);
  // λ = 0 is LS (triangular path) and the stacked path at a vanishing λ and the normal equations agree.
  EXPECT_LE(test::max_rel(m.solve(p, 1e-300), ls), 1e-10);
  EXPECT_LE(test::max_rel(m.solve_normal(p, 0.0), ls), 1e-8);
  // A moderate λ: stacked QR against the normal equations (AᵀA + 3NλI)c = AᵀS.
  const double ref = m.gram().trace() / (double(m.rows()) * 24);
  for (double f : {1e-4, 1e-2, 1.0})
    EXPECT_LE(test::max_rel(m.solve(p, f * ref), m.solve_normal(p, f * ref)), 1e-9) << f;
  // λ → ∞ drives Ĉ → 0, monotonically in norm.
  double prev = rms(ls);
  for (double f : {1e-2, 1.0, 1e2, 1e6, 1e12}) {
    const double r = rms(m.solve(p, f * ref));
    EXPECT_LE(r, prev * (1 + 1e-12));
    prev = r;
  }
  EXPECT_LE(prev, 1e-9 * rms(st.c));
  EXPECT_THROW(m.solve(p, -1e-20), InputError);
  EXPECT_THROW(m.solve_normal(p, std::nan("")), InputError);
}

// The paper's invariance: X, Y, Z → A, E, T (orthogonal) leaves Ĉ unchanged — with DWS and
// readout noise, so that Ĉ ≠ C, for LS and Tikhonov.
TEST(Estimators, AetInvariance) {
  const Sim st = make_setup(16000, 0.05e-9, 3e-6);
  const LinearModel xyz(st.a), aet(st.a_aet);
  const Projected px = xyz.project(st.s_baked), pa = aet.project(st.s_baked_aet);
  const double lam = 1e-3 * xyz.gram().trace() / (double(xyz.rows()) * 24);
  for (double l : {0.0, lam}) {
    const Coefficients cx = xyz.solve(px, l), ca = aet.solve(pa, l);
    std::cout << "lambda " << l << ": |Ĉ_AET − Ĉ_XYZ|/max = " << test::max_rel(ca, cx)
              << ", |Ĉ − C|/max = " << test::max_rel(cx, st.c) << "\n";
    EXPECT_LE(test::max_rel(ca, cx), 1e-9);
    EXPECT_GT(test::max_rel(cx, st.c), 1e-4);  // the noise matters, so the invariance is not trivial
  }
}

// S(C) = S0 + A_true·C after TDI and filtering: Ĉ from the projected S0 and A_true equals Ĉ from a
// readout with C baked in before TDI.
TEST(Estimators, ReuseIdentity) {
  const Sim st = make_setup(16000, 0.05e-9, 3e-6);
  const LinearModel m(st.a);
  const ReadoutModel split(m, st.s0, st.a_true), baked(m, st.s_baked);
  const double lam = heuristic_lambda(0.2e-9);
  for (double l : {0.0, lam}) {
    const Coefficients a = m.solve(split.at(st.c), l), b = m.solve(baked.at(st.c), l);
    std::cout << "reuse vs baked, lambda " << l << ": " << test::max_rel(a, b) << "\n";
    EXPECT_LE(test::max_rel(a, b), 1e-9);
  }
  // Another coefficient set on the same simulation only needs the 24 × 24 product.
  const Coefficients c2 = equal_coefficients(2.3e-3);
  const Coefficients z = m.solve(split.at(equal_coefficients(0.0)));
  const Coefficients e2 = m.solve(split.at(c2));
  // Linearity of the estimator in C: Ĉ(C2) − Ĉ(0) = (AᵀA)⁻¹AᵀA_true·C2.
  const Eigen::Map<const Eigen::VectorXd> cv(c2.data(), 24);
  const Eigen::VectorXd lin = m.gram().ldlt().solve(st.a.transpose() * (st.a_true * cv));
  Coefficients d;
  for (std::size_t k = 0; k < 24; ++k) d[k] = e2[k] - z[k];
  Coefficients linc;
  for (std::size_t k = 0; k < 24; ++k) linc[k] = lin(Eigen::Index(k));
  EXPECT_LE(test::max_rel(d, linc), 1e-8);
}

TEST(Estimators, HeuristicLambda) {
  // max(n/0.2 nrad/√Hz, 1/8)·λ̄ (docs/physics-model.md "Paper errata": max, not min).
  EXPECT_DOUBLE_EQ(heuristic_lambda(0.2e-9), 1.64e-10);
  EXPECT_DOUBLE_EQ(heuristic_lambda(0.1e-9), 0.82e-10);
  EXPECT_DOUBLE_EQ(heuristic_lambda(0.0), 1.64e-10 / 8);
  EXPECT_DOUBLE_EQ(heuristic_lambda(0.01e-9), 1.64e-10 / 8);
  EXPECT_DOUBLE_EQ(heuristic_lambda(0.4e-9, 2e-10), 4e-10);
  EXPECT_THROW(heuristic_lambda(-1e-12), InputError);
}

TEST(Estimators, OptimalLambdaIsALocalMinimumAndFlagged) {
  const Sim st = make_setup(16000, 0.05e-9, 3e-5, 0.02);  // nearly degenerate φ: λ > 0 pays off
  const LinearModel m(st.a);
  const Projected p = m.project(st.s_baked);
  const OptimalLambda o = optimal_lambda(m, p, st.c);
  EXPECT_TRUE(o.uses_truth);
  const double ls = rms(difference(m.solve(p), st.c));
  std::cout << "optimal lambda " << o.lambda << ": RMS " << o.rms << " (LS " << ls << ")\n";
  EXPECT_LE(o.rms, ls);
  EXPECT_NEAR(o.rms, rms(difference(m.solve(p, o.lambda), st.c)), 1e-15);
  if (o.lambda > 0) {
    EXPECT_GE(rms(difference(m.solve(p, o.lambda * 1.5), st.c)), o.rms);
    EXPECT_GE(rms(difference(m.solve(p, o.lambda / 1.5), st.c)), o.rms);
  }
  EXPECT_THROW(optimal_lambda(m, p, st.c, 1.0, 0.5), InputError);
}

// The in-place factorisation (moved matrix) is the copying one bit for bit; releasing the
// Householder vectors keeps every solve and forbids further projections.
TEST(Estimators, InPlaceFactorisationAndReleasedProjection) {
  const Sim st = make_setup(16000, 0.2e-9, 3e-5, 0.02);
  const LinearModel copied(st.a);
  LinearModel moved{Eigen::MatrixXd(st.a)};
  const Projected p = copied.project(st.s_baked), q = moved.project(st.s_baked);
  EXPECT_EQ(p.q, q.q);
  EXPECT_EQ(p.ats, q.ats);
  moved.release_projection();
  EXPECT_THROW(moved.project(st.s_baked), std::logic_error);
  EXPECT_THROW(moved.project_columns(st.a), std::logic_error);
  EXPECT_EQ(moved.rank(), copied.rank());
  EXPECT_EQ(moved.condition(), copied.condition());
  for (double lambda : {0.0, 1e-10}) EXPECT_EQ(moved.solve(p, lambda), copied.solve(p, lambda));
}

TEST(Estimators, BadShapes) {
  EXPECT_THROW(LinearModel(Eigen::MatrixXd::Ones(100, 23)), InputError);
  EXPECT_THROW(LinearModel(Eigen::MatrixXd::Ones(10, 24)), InputError);
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(200, 24);
  const LinearModel m(a);
  EXPECT_THROW(m.project(Eigen::VectorXd::Ones(199)), InputError);
  a(3, 4) = std::nan("");
  EXPECT_THROW(LinearModel{a}, InputError);
  EXPECT_THROW(ReadoutModel(m, Eigen::VectorXd::Ones(200), Eigen::MatrixXd::Ones(200, 23)), InputError);
}

}  // namespace
}  // namespace ttlsim::inference
