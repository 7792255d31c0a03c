// MOSA attitude EOM (paper Eq. eom-mosa-attitude): constant torque gives φ = T t²/(2I); every
// gyroscopic term has the form v × (I ω_H), so without torque |I_mo ω_H/B| is conserved whatever the
// spacecraft and the orbital frame do; the hinge does not drag the MOSA (the paper's model); η is free.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

ttlsim::PlantParameters mosa_params() {
  ttlsim::PlantParameters p;
  p.spacecraft.mass = 2000.0;
  p.spacecraft.inertia = Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal();
  const Mat3 tilt = cardan_matrix(Vec3(0.3, -0.2, 0.1));
  p.mosa.inertia = tilt.transpose() * Eigen::Vector3d(4.0, 6.0, 6.5).asDiagonal() * tilt;
  p.mosa.housing_radius = 0.6;
  p.mosa.housing_z = 0.0;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  p.test_mass.stiffness = 0.0;
  return p;
}

TEST(Mosa, ConstantTorqueAboutThePhiAxisGivesQuadraticAngle) {
  ttlsim::PlantParameters p = mosa_params();
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.5).asDiagonal();
  SpacecraftPlant plant(p);
  ActuationInput act;
  act.mosa_torque[0] = Vec3(0.0, 0.0, 1e-9);
  act.mosa_torque[1] = Vec3(0.0, 0.0, -1e-9);  // t_H1 = −t_H2, the paper's MOSA actuation
  for (int k = 0; k < 16 * 500; ++k) plant.step(act, {});
  const double t = plant.time();
  const double expected = 1e-9 * t * t / (2.0 * 6.5);
  EXPECT_NEAR(mosa_alpha(plant.state(), 0)(2), expected, 1e-12 * expected);
  EXPECT_NEAR(mosa_alpha(plant.state(), 1)(2), -expected, 1e-12 * expected);
  // The paper's spacecraft EOM carries no MOSA reaction torque: the spacecraft stays at rest.
  EXPECT_EQ(sc_alpha(plant.state()).norm(), 0.0);
}

TEST(Mosa, EtaIsFreeAndRespondsToTorque) {
  ttlsim::PlantParameters p = mosa_params();
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.5).asDiagonal();
  SpacecraftPlant plant(p);
  ActuationInput act;
  act.mosa_torque[1] = Vec3(0.0, 2e-9, 0.0);
  for (int k = 0; k < 16 * 100; ++k) plant.step(act, {});
  const double t = plant.time();
  EXPECT_NEAR(mosa_alpha(plant.state(), 1)(1), 2e-9 * t * t / (2.0 * 6.0), 1e-12 * 2e-9 * t * t / 12.0);
}

TEST(Mosa, TorqueFreeAngularMomentumMagnitudeIsConserved) {
  SpacecraftPlant plant(mosa_params());
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(2e-3, -1e-3, 3e-3);  // spacecraft tumbling (torque-free)
  mosa_omega(x, 0) = Vec3(1e-3, 2e-3, -1.5e-3);
  mosa_omega(x, 1) = Vec3(-2e-3, 0.5e-3, 1e-3);
  plant.reset(x);
  OrbitInput o;
  o.omega_OJ = Vec3(0.0, 3e-4, 1e-3);
  o.breathing_angle = 1.05;
  const Mat3& i_mo = plant.dynamics().parameters().mosa.inertia;
  const double h0 = (i_mo * mosa_omega(x, 0)).norm(), h1 = (i_mo * mosa_omega(x, 1)).norm();
  double worst = 0.0;
  for (int k = 0; k < 16 * 2000; ++k) {
    plant.step({}, o);
    worst = std::max(worst, std::abs((i_mo * mosa_omega(plant.state(), 0)).norm() / h0 - 1.0));
    worst = std::max(worst, std::abs((i_mo * mosa_omega(plant.state(), 1)).norm() / h1 - 1.0));
  }
  EXPECT_LE(worst, 1e-11);
  // And the MOSAs did move: the couplings rotated I·ω_H substantially.
  EXPECT_GT((i_mo * mosa_omega(plant.state(), 0) - i_mo * mosa_omega(x, 0)).norm(), 0.1 * h0);
}

TEST(Mosa, SpacecraftRotationDoesNotDragAMosaAtRest) {
  SpacecraftPlant plant(mosa_params());
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(1e-4, 2e-4, -3e-4);
  plant.reset(x);
  ActuationInput act;
  act.thrust_torque = Vec3(1e-3, 0.0, -1e-3);
  OrbitInput o;
  o.omega_OJ = Vec3(0.0, 0.0, 2e-7);
  for (int k = 0; k < 16 * 100; ++k) plant.step(act, o);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(mosa_alpha(plant.state(), i).norm(), 0.0);
    EXPECT_EQ(mosa_omega(plant.state(), i).norm(), 0.0);
  }
}

}  // namespace
