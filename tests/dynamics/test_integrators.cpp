// The two integrators of the plant: the hand-written RKF45 uses ARKODE's Fehlberg 6(4)5 table and its
// 5th-order solution, converges at order 5, sees a held input change at once (the FSAL pitfall), and
// agrees with ARKODE under a representative closed loop (a day-long version is dynamics_day_agreement).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>
// arkode_butcher.h uses FILE without including <cstdio>.
#include <arkode/arkode_butcher_erk.h>

#include "dynamics/rkf45.hpp"
#include "representative_loop.hpp"

namespace {

using namespace ttlsim::dynamics;
using ttlsim::testing::representative_input;
using ttlsim::testing::representative_orbit;
using ttlsim::testing::representative_parameters;
using ttlsim::testing::worst_block_disagreement;

TEST(Integrators, FastPathUsesArkodesFehlbergTableAndItsFifthOrderSolution) {
  ARKodeButcherTable b = ARKodeButcherTable_LoadERK(ARKODE_FEHLBERG_6_4_5);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->stages, 6);
  EXPECT_EQ(b->q, 5);  // order of the propagated solution (weights b)
  EXPECT_EQ(b->p, 4);  // order of the embedding (weights d), used only for error control
  using namespace fehlberg45;
  const double c[6] = {0.0, c2, c3, c4, c5, c6};
  const double a[6][6] = {
      {0}, {a21}, {a31, a32}, {a41, a42, a43}, {a51, a52, a53, a54}, {a61, a62, a63, a64, a65}};
  const double w[6] = {b1, b2, b3, b4, b5, b6};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(b->c[i], c[i]) << i;
    EXPECT_EQ(b->b[i], w[i]) << i;
    for (int j = 0; j < 6; ++j) EXPECT_EQ(b->A[i][j], a[i][j]) << i << "," << j;
  }
  ARKodeButcherTable_Free(b);
}

TEST(Integrators, FastPathConvergesAtOrderFive) {
  // y' = −2 t y, y(0) = 1 → y = exp(−t²) on [0, 2].
  using V = Eigen::Matrix<double, 1, 1>;
  auto f = [](double t, const V& y) { return V(-2.0 * t * y(0)); };
  std::vector<double> err;
  for (int n : {20, 40, 80}) {
    const double h = 2.0 / n;
    V y(1.0);
    for (int k = 0; k < n; ++k) y = rkf45_step(f, k * h, y, h);
    err.push_back(std::abs(y(0) - std::exp(-4.0)));
  }
  EXPECT_NEAR(std::log2(err[0] / err[1]), 5.0, 0.3);
  EXPECT_NEAR(std::log2(err[1] / err[2]), 5.0, 0.3);
}

TEST(Integrators, ArkodeSeesAHeldInputChangeAtOnce) {
  // A torque that flips sign every step: without ERKStepReset the first stage of each ARKODE step
  // would use the previous step's torque and the two paths would differ at first order.
  const auto p = representative_parameters();
  SpacecraftPlant fast(p, {}, Integrator::rkf45), ref(p, {}, Integrator::arkode);
  for (int k = 0; k < 200; ++k) {
    ActuationInput u;
    u.thrust_torque = Vec3(1e-3, -2e-3, 1.5e-3) * (k % 2 == 0 ? 1.0 : -1.0);
    u.mosa_torque[0] = Vec3(0.0, 0.0, 1e-6) * (k % 3 == 0 ? 1.0 : -0.5);
    fast.step(u, {});
    ref.step(u, {});
  }
  const double scale = sc_omega(ref.state()).norm();
  ASSERT_GT(scale, 0.0);
  EXPECT_LE((sc_omega(fast.state()) - sc_omega(ref.state())).norm(), 1e-14 * scale);
  EXPECT_LE((mosa_alpha(fast.state(), 0) - mosa_alpha(ref.state(), 0)).norm(),
            1e-14 * mosa_alpha(ref.state(), 0).norm());
  EXPECT_EQ(ref.time(), 200.0 / 16.0);
}

TEST(Integrators, ArkodeEvaluatesSixStagesPlusOneEndOfStepDerivative) {
  const auto p = representative_parameters();
  const SpacecraftDynamics model(p);
  ArkodeStepper stepper(1.0 / 16.0);
  PlantState x = PlantState::Zero();
  for (int k = 0; k < 10; ++k) {
    const double t = k / 16.0;
    stepper.step(model, SpacecraftDynamics::step_inputs(t, {}, {}, x), t, x);
  }
  EXPECT_EQ(stepper.rhs_evaluations(), 70);
}

TEST(Integrators, PlantsCanBeMovedIntoContainers) {
  // The ARKODE stepper must not keep a pointer into a moved-from plant.
  const auto p = representative_parameters();
  std::vector<SpacecraftPlant> plants;
  for (int k = 0; k < 3; ++k)
    plants.emplace_back(p, DynamicsOptions{}, k == 0 ? Integrator::rkf45 : Integrator::arkode);
  plants.shrink_to_fit();
  std::vector<SpacecraftPlant> moved = std::move(plants);
  moved.push_back(SpacecraftPlant(p, {}, Integrator::arkode));
  ActuationInput u;
  u.thrust_torque = Vec3(1e-6, 2e-6, -1e-6);
  for (int k = 0; k < 100; ++k)
    for (auto& plant : moved) plant.step(u, representative_orbit(plant.time()));
  for (const auto& plant : moved) EXPECT_EQ(plant.state(), moved[0].state());
}

TEST(Integrators, FastPathAgreesWithArkodeUnderARepresentativeLoop) {
  const auto d = worst_block_disagreement(16 * 2000);
  EXPECT_LE(d.worst, 1e-12);
  EXPECT_GT(d.min_scale, 0.0);
  EXPECT_LT(d.max_angle, 1e-4);
  std::printf("fast path vs ARKODE over 2000 s: worst block relative difference %.3e (max angle %.2e rad)\n",
              d.worst, d.max_angle);
}

}  // namespace
