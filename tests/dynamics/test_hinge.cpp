// The MOSA mount ([mosa] hinge_*): θ_i, η_i and the common mode (φ_1 + φ_2)/2 held by a stiff, damped
// mount, torque −k·angle − c·rate added to Σt_Hi^rel of Eq. (eom-mosa-attitude); the opening mode
// φ_1 − φ_2 (the mechanism's symmetric actuation) untouched. Checked against the analytic damped
// oscillator, the static deflection under the gyroscopic torque, the unchanged opening equation, and
// the step-size guard.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

constexpr double two_pi = 6.283185307179586476925;

// Diagonal MOSA inertia (4, 6, 6.5) with a 2 Hz, ζ = 0.05 mount (the shipped design's numbers).
ttlsim::PlantParameters hinge_params(bool mount = true) {
  ttlsim::PlantParameters p;
  p.spacecraft.mass = 2000.0;
  p.spacecraft.inertia = Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal();
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.5).asDiagonal();
  p.mosa.housing_radius = 0.6;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  if (mount) {
    const double w = two_pi * 2.0, zeta = 0.05;
    p.mosa.hinge_stiffness_theta = 4.0 * w * w;
    p.mosa.hinge_stiffness_eta = 6.0 * w * w;
    p.mosa.hinge_damping_theta = 2.0 * zeta * 4.0 * w;
    p.mosa.hinge_damping_eta = 2.0 * zeta * 6.0 * w;
    p.mosa.hinge_stiffness_phi_common = 6.5 * w * w;
    p.mosa.hinge_damping_phi_common = 2.0 * zeta * 6.5 * w;
  }
  return p;
}

// Free response of I ẍ + c ẋ + k x = 0 from x(0) = x0, ẋ(0) = 0.
double damped(double inertia, double k, double c, double x0, double t) {
  const double wn = std::sqrt(k / inertia), zeta = c / (2.0 * std::sqrt(k * inertia));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return x0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

TEST(MosaMount, FreeResponseIsTheDampedOscillator) {
  const ttlsim::PlantParameters p = hinge_params();
  SpacecraftPlant plant(p);
  PlantState x = PlantState::Zero();
  mosa_alpha(x, 0) = Vec3(1e-6, 0.0, 0.0);
  mosa_alpha(x, 1) = Vec3(0.0, 1e-6, 0.0);
  plant.reset(x);
  double worst_theta = 0.0, worst_eta = 0.0;
  for (int k = 0; k < 16 * 10; ++k) {
    plant.step({}, {});
    const double t = plant.time();
    const auto& m = p.mosa;
    worst_theta =
        std::max(worst_theta, std::abs(mosa_alpha(plant.state(), 0)(0) -
                                       damped(4.0, m.hinge_stiffness_theta, m.hinge_damping_theta, 1e-6, t)));
    worst_eta =
        std::max(worst_eta, std::abs(mosa_alpha(plant.state(), 1)(1) -
                                     damped(6.0, m.hinge_stiffness_eta, m.hinge_damping_eta, 1e-6, t)));
  }
  std::printf(
      "10 s of free mount response (2 Hz, zeta 0.05, 1 urad): |RKF45 - analytic| theta %.3g, eta %.3g rad\n",
      worst_theta, worst_eta);
  // RKF45 at ω·dt = 0.79: the per-step error (ω dt)⁶/720·x ≈ 3e-10 rad accumulates over 20 periods.
  EXPECT_LT(worst_theta, 2e-8);
  EXPECT_LT(worst_eta, 2e-8);
  // The φ hinge and the other axes are not excited.
  EXPECT_EQ(mosa_alpha(plant.state(), 0)(2), 0.0);
  EXPECT_EQ(mosa_alpha(plant.state(), 1)(2), 0.0);
}

TEST(MosaMount, CommonPhiModeIsTheDampedOscillatorAndTheOpeningStaysFree) {
  // φ_1 = 1 µrad, φ_2 = 3 µrad: common mode c = 2 µrad (held, I_zz = 6.5) and opening −2 µrad (free).
  const ttlsim::PlantParameters p = hinge_params();
  SpacecraftPlant plant(p);
  PlantState x = PlantState::Zero();
  mosa_alpha(x, 0)(2) = 1e-6;
  mosa_alpha(x, 1)(2) = 3e-6;
  plant.reset(x);
  double worst = 0.0, opening = 0.0;
  for (int k = 0; k < 16 * 10; ++k) {
    plant.step({}, {});
    const double p1 = mosa_alpha(plant.state(), 0)(2), p2 = mosa_alpha(plant.state(), 1)(2);
    const double c =
        damped(6.5, p.mosa.hinge_stiffness_phi_common, p.mosa.hinge_damping_phi_common, 2e-6, plant.time());
    worst = std::max(worst, std::abs(0.5 * (p1 + p2) - c));
    opening = std::max(opening, std::abs(p1 - p2 + 2e-6));
  }
  std::printf("10 s of common-mode response: |RKF45 - analytic| %.3g rad; opening change %.3g rad\n", worst,
              opening);
  EXPECT_LT(worst, 4e-8);
  EXPECT_LT(opening, 1e-20);
}

TEST(MosaMount, GyroscopicTorqueGivesTheStaticDeflection) {
  // Spacecraft spinning steadily about its principal x-axis (ω_B/O = (w_s, 0, 0), O static) and
  // the MOSAs opening at ±w about φ: the term (T_HB ω_B/O) × I_mo ω_H/B of Eq. (eom-mosa-attitude) is a
  // constant torque τ = (w_s sin a, w_s cos a, 0)·I_zz w with a = φ_b/2 + φ, which the mount balances
  // at θ = τ_x/k_θ, η = τ_y/k_η. Without the mount the same torque makes θ, η grow as τ t²/(2I).
  const double ws = 1e-3, w = 1e-6;
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(ws, 0.0, 0.0);
  mosa_omega(x, 0) = Vec3(0.0, 0.0, w);
  mosa_omega(x, 1) = Vec3(0.0, 0.0, -w);  // the opening mode: the common-mode mount stays unloaded
  const ttlsim::PlantParameters p = hinge_params();
  SpacecraftPlant plant(p), free_plant(hinge_params(false));
  plant.reset(x);
  free_plant.reset(x);
  for (int k = 0; k < 16 * 60; ++k) {
    plant.step({}, {});
    free_plant.step({}, {});
  }
  const OrbitInput still;
  const double a = 0.5 * still.breathing_angle + mosa_alpha(plant.state(), 0)(2);
  const double theta = ws * std::sin(a) * 6.5 * w / p.mosa.hinge_stiffness_theta;
  const double eta = ws * std::cos(a) * 6.5 * w / p.mosa.hinge_stiffness_eta;
  const Vec3 m = mosa_alpha(plant.state(), 0);
  std::printf("static deflection after 60 s: theta %.6g (expected %.6g), eta %.6g (expected %.6g) rad\n",
              m(0), theta, m(1), eta);
  EXPECT_NEAR(m(0), theta, 1e-4 * std::abs(theta));
  EXPECT_NEAR(m(1), eta, 1e-4 * std::abs(eta));
  // Free axes: a drift many orders above the held deflection.
  EXPECT_GT(std::abs(mosa_alpha(free_plant.state(), 0)(1)), 1e4 * std::abs(eta));
}

TEST(MosaMount, PhiEquationIsUnchanged) {
  // The paper's actuation t_H1 = −t_H2 about φ alone: θ, η and φ_1 + φ_2 stay zero, so the mount adds
  // nothing and φ is bit-identical to the plant without a mount (the paper's Eq. eom-mosa-attitude).
  SpacecraftPlant held(hinge_params()), free_plant(hinge_params(false));
  ActuationInput act;
  act.mosa_torque[0] = Vec3(0.0, 0.0, 1e-9);
  act.mosa_torque[1] = Vec3(0.0, 0.0, -1e-9);
  for (int k = 0; k < 16 * 100; ++k) {
    held.step(act, {});
    free_plant.step(act, {});
  }
  EXPECT_EQ(held.state(), free_plant.state());
  EXPECT_GT(std::abs(mosa_alpha(held.state(), 0)(2)), 1e-7);
}

TEST(MosaMount, RejectsAModeTooFastForTheStep) {
  ttlsim::PlantParameters p = hinge_params();
  p.mosa.hinge_stiffness_eta = 6.0 * std::pow(two_pi * 3.0, 2);  // 3 Hz: ω·dt = 1.18 at 16 Hz
  EXPECT_THROW(SpacecraftPlant{p}, ttlsim::InputError);
  p = hinge_params();
  p.mosa.hinge_damping_theta = 200.0;  // overdamped, fast root (c + √(c² − 4kI))/(2I) = 47 1/s
  EXPECT_THROW(SpacecraftPlant{p}, ttlsim::InputError);
  EXPECT_NO_THROW(SpacecraftPlant{hinge_params()});
}

}  // namespace
