// Test-mass and spacecraft translation: a free test mass stays inertially fixed while the spacecraft
// accelerates, rotates and sits in a rotating orbital frame; the relative acceleration under thrust
// is −F/m_sc; electrostatic forces act on the TM and, in reaction, on the spacecraft; the coupling
// switch of Results: Exp. 2 removes exactly the two named terms; the stiffness gives ω² = K.
#include <gtest/gtest.h>

#include <cmath>

#include "axis_angle.hpp"
#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

ttlsim::PlantParameters testmass_params(double stiffness = 0.0) {
  ttlsim::PlantParameters p;
  p.spacecraft.mass = 2000.0;
  const Mat3 tilt = cardan_matrix(Vec3(0.1, 0.2, -0.3));
  p.spacecraft.inertia = tilt.transpose() * Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal() * tilt;
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.0).asDiagonal();
  p.mosa.housing_radius = 0.6;
  p.mosa.housing_z = 0.05;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  p.test_mass.stiffness = stiffness;
  return p;
}

using ttlsim::testing::passive_axis_angle;

TEST(TestMass, RelativeAccelerationUnderConstantThrustIsMinusForceOverSpacecraftMass) {
  SpacecraftPlant plant(testmass_params());
  ActuationInput act;
  act.thrust_force = Vec3(3e-4, -2e-4, 5e-4);  // N, B frame (no rotation: B = O = J)
  const OrbitInput still;
  const double m = plant.dynamics().parameters().spacecraft.mass;
  const StepInputs in = SpacecraftDynamics::step_inputs(0.0, act, still, PlantState::Zero());
  const PlantState dx = plant.dynamics().derivative(in, 0.0, PlantState::Zero());
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LE((tm_velocity(dx, i) + act.thrust_force / m).norm(), 1e-15 * act.thrust_force.norm() / m);
  EXPECT_LE((sc_velocity(dx) - act.thrust_force / m).norm(), 1e-15 * act.thrust_force.norm() / m);
  for (int k = 0; k < 16 * 100; ++k) plant.step(act, still);
  const double t = plant.time();
  const Vec3 expected = -act.thrust_force * t * t / (2.0 * m);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LE((tm_position(plant.state(), i) - expected).norm(), 1e-12 * expected.norm());
}

TEST(TestMass, FreeTestMassStaysInertiallyFixedWhileTheSpacecraftManoeuvres) {
  // Spacecraft thrusting and torqued (tens of mrad of rotation) inside an orbital frame rotating at
  // 1e-3 rad/s: the free TM's inertial position and velocity must not change. This exercises the
  // Euler, centrifugal and Coriolis terms of the TM equation and of the translation in O together.
  SpacecraftPlant plant(testmass_params());
  const Vec3 n = Vec3(0.2, -0.3, 1.0).normalized();
  const double rate = 1e-3;
  ActuationInput act;
  act.thrust_force = Vec3(2e-2, -1e-2, 3e-2);
  act.thrust_torque = Vec3(1e-2, -2e-2, 1.5e-2);
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(1e-4, 2e-4, -1e-4);
  sc_alpha(x) = Vec3(0.01, -0.02, 0.03);
  // TM at its housing centre, inertially at rest: relative velocity −ω_B/J × r_H.
  const Vec3 w_total = sc_omega(x) + T_BO(sc_alpha(x)) * (rate * n);
  for (std::size_t i = 0; i < 2; ++i) tm_velocity(x, i) = -w_total.cross(plant.dynamics().housing(i));
  plant.reset(x);
  auto orbit = [&](double t) {
    OrbitInput o;
    o.omega_OJ = rate * n;
    o.T_OJ = passive_axis_angle(n, rate * t);
    return o;
  };
  // Inertial (J) position of TM i: O's origin is at rest in J here.
  auto tm_inertial = [&](std::size_t i) {
    const PlantState& s = plant.state();
    const Mat3 t_jo = orbit(plant.time()).T_OJ.transpose();
    const Mat3 t_ob = T_BO(sc_alpha(s)).transpose();
    return Vec3(t_jo * (sc_position(s) + t_ob * (plant.dynamics().housing(i) + tm_position(s, i))));
  };
  const Vec3 p0 = tm_inertial(0), p1 = tm_inertial(1);
  for (int k = 0; k < 16 * 200; ++k) plant.step(act, orbit(plant.time()));
  const double travelled = sc_position(plant.state()).norm();
  EXPECT_GT(travelled, 0.1);
  EXPECT_GT(sc_alpha(plant.state()).norm(), 0.1);
  EXPECT_LE((tm_inertial(0) - p0).norm(), 1e-12 * (travelled + 0.6));
  EXPECT_LE((tm_inertial(1) - p1).norm(), 1e-12 * (travelled + 0.6));
  std::printf("free TM drift over 200 s of manoeuvre: %.3e m (s/c moved %.3f m)\n",
              (tm_inertial(0) - p0).norm(), travelled);
}

TEST(TestMass, ElectrostaticForceActsOnTheTestMassAndInReactionOnTheSpacecraft) {
  SpacecraftPlant plant(testmass_params());
  ActuationInput act;
  act.tm_force[1] = Vec3(1e-9, 2e-9, -1e-9);  // H_2 frame
  const OrbitInput still;
  const auto& p = plant.dynamics().parameters();
  const StepInputs in = SpacecraftDynamics::step_inputs(0.0, act, still, PlantState::Zero());
  const PlantState dx = plant.dynamics().derivative(in, 0.0, PlantState::Zero());
  const Vec3 f_b = T_HB(Vec3::Zero(), in.half_breathing[1]).transpose() * act.tm_force[1];
  const double reduced = 1.0 / p.test_mass.mass + 1.0 / p.spacecraft.mass;
  EXPECT_LE((tm_velocity(dx, 1) - f_b * reduced).norm(), 1e-15 * f_b.norm() * reduced);
  EXPECT_LE((tm_velocity(dx, 0) - f_b / p.spacecraft.mass).norm(), 1e-15 * f_b.norm() / p.spacecraft.mass);
  EXPECT_LE((sc_velocity(dx) + f_b / p.spacecraft.mass).norm(), 1e-15 * f_b.norm() / p.spacecraft.mass);
  // The force is applied along H_2: at 60° breathing its x component lies along the right housing.
  EXPECT_NEAR(f_b.dot(Vec3(std::cos(M_PI / 6), -std::sin(M_PI / 6), 0.0)), 1e-9, 1e-24);
}

TEST(TestMass, CouplingSwitchRemovesThrustAndEulerTerms) {
  ActuationInput act;
  act.thrust_force = Vec3(1e-3, 2e-3, -1e-3);
  act.thrust_torque = Vec3(1e-4, -2e-4, 3e-4);
  const OrbitInput still;
  SpacecraftDynamics on(testmass_params(), {.tm_coupling = true});
  SpacecraftDynamics off(testmass_params(), {.tm_coupling = false});
  const StepInputs in = SpacecraftDynamics::step_inputs(0.0, act, still, PlantState::Zero());
  const PlantState don = on.derivative(in, 0.0, PlantState::Zero());
  const PlantState doff = off.derivative(in, 0.0, PlantState::Zero());
  const Vec3 w_dot = sc_omega(don);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 expected = -act.thrust_force / 2000.0 - w_dot.cross(on.housing(i));
    EXPECT_LE((tm_velocity(don, i) - expected).norm(), 1e-15 * expected.norm());
    EXPECT_EQ(tm_velocity(doff, i).norm(), 0.0);
  }
  EXPECT_EQ(sc_omega(don), sc_omega(doff));
  EXPECT_EQ(sc_velocity(don), sc_velocity(doff));
}

TEST(TestMass, PositiveStiffnessOscillatesAtRootK) {
  const double k = 1e-4;
  SpacecraftPlant plant(testmass_params(k));
  PlantState x = PlantState::Zero();
  tm_position(x, 0) = Vec3(1e-6, -2e-6, 0.5e-6);
  plant.reset(x);
  const OrbitInput still;
  for (int k_step = 0; k_step < 16 * 1000; ++k_step) plant.step({}, still);
  const double t = plant.time();
  const Vec3 expected = tm_position(x, 0) * std::cos(std::sqrt(k) * t);
  EXPECT_LE((tm_position(plant.state(), 0) - expected).norm(), 1e-11 * tm_position(x, 0).norm());
}

TEST(TestMass, NegativeStiffnessGrowsAsCosh) {
  const double k = -1e-6;  // the shipped (LISA Pathfinder order) destabilising stiffness
  SpacecraftPlant plant(testmass_params(k));
  PlantState x = PlantState::Zero();
  tm_position(x, 1) = Vec3(1e-9, 0.0, 0.0);
  plant.reset(x);
  for (int k_step = 0; k_step < 16 * 3000; ++k_step) plant.step({}, {});
  const double expected = 1e-9 * std::cosh(std::sqrt(-k) * plant.time());
  EXPECT_NEAR(tm_position(plant.state(), 1)(0), expected, 1e-12 * expected);
}

}  // namespace
