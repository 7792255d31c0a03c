// Noise-free closed loop of one spacecraft on the non-linear plant (issue 5 checks):
// a perturbed initial state settles on the target attitude despite the orbital-frame terms, and the
// trajectory equals the linear closed loop the analysis of control/ builds from the same matrices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closedloop/spacecraft_loop.hpp"
#include "control/loop_analysis.hpp"
#include "core/parameters.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;
using dynamics::PlantState;
using dynamics::Vec3;

namespace {

std::filesystem::path params_file() { return ttlsim::testing::source_dir() / "params/lisa.toml"; }

// A rotating orbital frame (yearly rate, slightly tilted and wobbling) and a breathing angle
// moving by ±0.5° per day: every orbital-frame term of Eq. (eom-sc-attitude) is non-zero.
dynamics::OrbitInput orbit(double t) {
  const double rate = 2.0 * M_PI / 3.15581e7, w = 2.0 * M_PI / 1e4;
  dynamics::OrbitInput o;
  o.omega_OJ = rate * Vec3(0.05 * std::sin(w * t), 0.03, 1.0);
  o.omega_dot_OJ = rate * Vec3(0.05 * w * std::cos(w * t), 0.0, 0.0);
  o.T_OJ = dynamics::rot_z(rate * t);
  o.breathing_angle = M_PI / 3.0 + 0.0087 * std::sin(2.0 * M_PI * t / 86400.0);
  return o;
}

// 1 µrad in Θ, H, Φ (spacecraft) and/or in the MOSA opening mode (φ1 = +1, φ2 = −1 µrad). MOSA η_i,
// θ_i and the common mode (φ1 + φ2)/2 are not actuated by the paper's DFACS
// (docs/physics-model/control.md): they keep their initial value, so they start at zero.
PlantState perturbed(bool spacecraft = true, bool mosa = true) {
  PlantState x = PlantState::Zero();
  if (spacecraft) dynamics::sc_alpha(x) = Vec3::Constant(1e-6);
  if (mosa) {
    dynamics::mosa_alpha(x, 0)(2) = 1e-6;
    dynamics::mosa_alpha(x, 1)(2) = -1e-6;
  }
  return x;
}

struct Late {
  Eigen::Matrix<double, 9, 1> angle = Eigen::Matrix<double, 9, 1>::Zero();  // Θ H Φ, θ1 η1 φ1, θ2 η2 φ2
  double dws = 0.0;                                                         // noise-free DWS, 4 angles
  double tm = 0.0;                                                          // TM offsets [m]
};

// Runs 2600 s from x0 and returns the largest values in 2000–2600 s (rotating orbital frame, or a
// static one with φ_b = π/3).
Late run(const PlantState& x0, bool rotating = true) {
  const Parameters p = load_parameters(params_file());
  closedloop::SpacecraftLoop loop(p.plant, control::load_dfacs(params_file()));
  loop.reset(x0);
  Late l;
  const int n_settle = 2000 * 16, n_total = 2600 * 16;
  for (int k = 0; k < n_total; ++k) {
    loop.step(rotating ? orbit(loop.time()) : dynamics::OrbitInput{});
    if (k < n_settle) continue;  // readout() is of the state at the start of step k
    const PlantState& x = loop.state();
    Eigen::Matrix<double, 9, 1> a;
    a << dynamics::sc_alpha(x), dynamics::mosa_alpha(x, 0), dynamics::mosa_alpha(x, 1);
    l.angle = l.angle.cwiseMax(a.cwiseAbs());
    for (const auto& d : loop.readout().dws.mosa) l.dws = std::max({l.dws, std::abs(d.eta), std::abs(d.phi)});
    for (std::size_t i = 0; i < 2; ++i)
      l.tm = std::max(l.tm, dynamics::tm_position(x, i).cwiseAbs().maxCoeff());
  }
  std::printf("2000-2600 s: angles (Θ H Φ | θ1 η1 φ1 | θ2 η2 φ2) [rad]:");
  for (int i = 0; i < 9; ++i) std::printf(" %.2g", l.angle(i));
  std::printf("; DWS %.2g rad; TM %.2g m\n", l.dws, l.tm);
  return l;
}

}  // namespace

TEST(ClosedLoopSettling, SpacecraftPerturbationSettlesBelow1e12RadAfter2000s) {
  const Late l = run(perturbed(true, false));
  EXPECT_LT(l.angle.maxCoeff(), 1e-12);
  EXPECT_LT(l.dws, 1e-12);
  EXPECT_LT(l.tm, 1e-9);  // drag-free and suspension keep the test masses centred
}

TEST(ClosedLoopSettling, MosaPerturbationSettlesTheActuatedAnglesAndThePointing) {
  // The MOSA opening transient (Δφ_i = ∓1 µrad) in the rotating orbital frame leaves the free MOSA
  // θ_i, η_i (no hinge stiffness, not actuated: the paper's model, Methods: Dynamics) with a
  // constant drift rate ~Ω_⊥·(I_zz/I_xx)·Δφ ≈ 8e-15 rad/s from the term [T_HB T_BO T_OJ ω_O/J] ×
  // [I_mo ω_H/B] of Eq. (eom-mosa-attitude); the attitude loop points through it (H absorbs
  // −(η1 + η2)/√3). The actuated MOSA φ_i, spacecraft Θ, Φ and every DWS angle settle below 1e-12 rad.
  const Late l = run(perturbed(false, true));
  EXPECT_LT(l.dws, 1e-12);
  for (int i : {0, 2, 5, 8}) EXPECT_LT(l.angle(i), 1e-12) << "angle " << i;  // Θ, Φ, φ1, φ2
  EXPECT_LT(l.angle.maxCoeff(), 1e-10);  // the drifting free modes (and H following η)
}

TEST(ClosedLoopSettling, CombinedPerturbationSettlesEveryAngleInAStaticFrame) {
  // Without the orbital rate nothing drives the free modes: 1 µrad in Θ, H, Φ and φ1 = −φ2 together
  // settle every one of the nine angles below 1e-12 rad after 2000 s.
  const Late l = run(perturbed(true, true), false);
  EXPECT_LT(l.angle.maxCoeff(), 1e-12);
  EXPECT_LT(l.dws, 1e-12);
}

TEST(ClosedLoopSettling, CombinedPerturbationSettlesThePointingInTheRotatingFrame) {
  const Late l = run(perturbed(true, true));
  EXPECT_LT(l.dws, 1e-12);
  for (int i : {0, 2, 5, 8}) EXPECT_LT(l.angle(i), 1e-12) << "angle " << i;
}

TEST(ClosedLoopSettling, NonLinearTrajectoryEqualsLinearModel) {
  // Static orbital frame and φ_b = π/3: the non-linear closed loop from a 1 µrad perturbation must
  // follow x[k+1] = A_cl x[k] of control::closed_loop_matrix (same [dfacs] matrices, ZOH plant,
  // one-sample delay) up to second-order terms (~1e-6 relative at 1 µrad).
  const Parameters p = load_parameters(params_file());
  const control::DfacsConfig cfg = control::load_dfacs(params_file());
  closedloop::SpacecraftLoop loop(p.plant, cfg);
  loop.reset(perturbed());
  const control::LoopModel m = control::angular_model(cfg, control::load_analysis_parameters(params_file()));
  const Eigen::MatrixXd A = control::closed_loop_matrix(m);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.rows());
  z(0) = z(1) = z(2) = 1e-6;  // Θ, H, Φ
  z(3) = 2e-6;                // d = φ1 − φ2
  dynamics::OrbitInput still;
  double worst = 0.0;
  for (int k = 0; k < 600 * 16; ++k) {
    loop.step(still);
    z = A * z;
    const PlantState& x = loop.state();
    const Eigen::Vector4d nonlin(x(0), x(1), x(2),
                                 dynamics::mosa_alpha(x, 0)(2) - dynamics::mosa_alpha(x, 1)(2));
    worst = std::max(worst, (nonlin - z.head(4)).cwiseAbs().maxCoeff());
  }
  std::printf("largest |non-linear - linear| over 600 s: %.3g rad (perturbation 1e-6 rad)\n", worst);
  EXPECT_LT(worst, 1e-11);
}
