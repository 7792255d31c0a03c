// The test-mass cross-coupling switch of Results: Exp. 2 as a parameter (params [test_mass]
// coupling, scenario key dynamics.tm_coupling): with the shipped LISA plant, the TM relative
// acceleration responds to a spacecraft force by −F/m_B and to a spacecraft torque by −ω̇ × r_H/B
// (ω̇ = I_sc⁻¹τ from an independent solve) when it is on, and not at all when it is off; the
// electrostatic TM force keeps acting on its own TM either way; the loader validates the key.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/parameters.hpp"
#include "dynamics/spacecraft_plant.hpp"
#include "support/shared_data.hpp"

namespace {

using namespace ttlsim::dynamics;

std::filesystem::path shipped() { return ttlsim::testing::source_dir() / "params" / "lisa.toml"; }

ttlsim::PlantParameters lisa_plant(bool coupling) {
  ttlsim::PlantParameters p = ttlsim::load_parameters(shipped()).plant;
  p.test_mass.coupling = coupling;
  return p;
}

PlantState derivative_at_rest(const SpacecraftDynamics& d, const ActuationInput& act) {
  const OrbitInput still;
  const StepInputs in = SpacecraftDynamics::step_inputs(0.0, act, still, PlantState::Zero());
  return d.derivative(in, 0.0, PlantState::Zero());
}

TEST(TmCoupling, ShippedParametersHaveItOn) {
  EXPECT_TRUE(ttlsim::load_parameters(shipped()).plant.test_mass.coupling);
}

TEST(TmCoupling, SpacecraftForceReachesTheTestMassOnlyWhenOn) {
  ActuationInput act;
  act.thrust_force = Vec3(4e-5, -3e-5, 2e-5);  // N, B frame (the DFACS thrust scale)
  const SpacecraftDynamics on(lisa_plant(true)), off(lisa_plant(false));
  const double m_b = on.parameters().spacecraft.mass;
  const PlantState don = derivative_at_rest(on, act), doff = derivative_at_rest(off, act);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 expected = -act.thrust_force / m_b;  // ~2e-8 m/s² for a 2000 kg spacecraft
    EXPECT_LE((tm_velocity(don, i) - expected).norm(), 1e-15 * expected.norm());
    EXPECT_EQ(tm_velocity(doff, i), Vec3::Zero());
  }
  // The spacecraft itself is unaffected by the switch.
  EXPECT_EQ(sc_velocity(don), sc_velocity(doff));
  EXPECT_LE((sc_velocity(don) - act.thrust_force / m_b).norm(), 1e-15 * act.thrust_force.norm() / m_b);
}

TEST(TmCoupling, SpacecraftAngularAccelerationReachesTheTestMassThroughTheLeverArmOnlyWhenOn) {
  ActuationInput act;
  act.thrust_torque = Vec3(2e-6, -1e-6, 3e-6);  // N·m
  const SpacecraftDynamics on(lisa_plant(true)), off(lisa_plant(false));
  const auto& p = on.parameters();
  const Vec3 w_dot = p.spacecraft.inertia.partialPivLu().solve(act.thrust_torque);  // at rest: ω̇ = I⁻¹τ
  const PlantState don = derivative_at_rest(on, act), doff = derivative_at_rest(off, act);
  EXPECT_LE((sc_omega(don) - w_dot).norm(), 1e-14 * w_dot.norm());
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 r_h = housing_position(i, p.mosa.housing_radius, p.mosa.housing_z);
    const Vec3 expected = -w_dot.cross(r_h);
    // Lever arm: |ω̇ × r_H| ≤ |ω̇|·|r_H| and clearly non-zero at the housing radius.
    EXPECT_GT(expected.norm(), 0.3 * w_dot.norm() * r_h.norm());
    EXPECT_LE((tm_velocity(don, i) - expected).norm(), 1e-14 * expected.norm());
    EXPECT_EQ(tm_velocity(doff, i), Vec3::Zero());
  }
  EXPECT_EQ(sc_omega(don), sc_omega(doff));
}

TEST(TmCoupling, ElectrostaticForceActsOnItsTestMassEitherWay) {
  ActuationInput act;
  act.tm_force[0] = Vec3(0.0, 2e-10, -1e-10);  // N, H_1 frame
  const SpacecraftDynamics on(lisa_plant(true)), off(lisa_plant(false));
  const auto& p = on.parameters();
  const StepInputs in = SpacecraftDynamics::step_inputs(0.0, act, OrbitInput{}, PlantState::Zero());
  const Vec3 f_b = T_HB(Vec3::Zero(), in.half_breathing[0]).transpose() * act.tm_force[0];
  const PlantState don = derivative_at_rest(on, act), doff = derivative_at_rest(off, act);
  const Vec3 reduced = f_b * (1.0 / p.test_mass.mass + 1.0 / p.spacecraft.mass);  // TM + reaction on B
  EXPECT_LE((tm_velocity(don, 0) - reduced).norm(), 1e-15 * reduced.norm());
  EXPECT_LE((tm_velocity(doff, 0) - f_b / p.test_mass.mass).norm(), 1e-15 * f_b.norm() / p.test_mass.mass);
  EXPECT_EQ(tm_velocity(doff, 1), Vec3::Zero());  // the reaction on B no longer reaches TM 2
}

TEST(TmCoupling, IntegratedTestMassDriftUnderThrust) {
  // 100 s of constant thrust through the plant's integrator: on, each TM moves relative to its
  // housing as ẍ = −F/m_B − K x (the shipped K < 0), x = −F/(m_B s²)·(cosh(s t) − 1) with s² = −K;
  // off, it stays at its housing centre.
  ActuationInput act;
  act.thrust_force = Vec3(4e-5, -3e-5, 2e-5);
  SpacecraftPlant on(lisa_plant(true)), off(lisa_plant(false));
  for (int k = 0; k < 16 * 100; ++k) {
    on.step(act, OrbitInput{});
    off.step(act, OrbitInput{});
  }
  const auto& p = on.dynamics().parameters();
  ASSERT_LT(p.test_mass.stiffness, 0.0);
  const double t = on.time(), s2 = -p.test_mass.stiffness;
  const Vec3 expected = -act.thrust_force / p.spacecraft.mass * (std::cosh(std::sqrt(s2) * t) - 1.0) / s2;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LE((tm_position(on.state(), i) - expected).norm(), 1e-12 * expected.norm());
    EXPECT_EQ(tm_position(off.state(), i), Vec3::Zero());
  }
  EXPECT_EQ(sc_position(on.state()), sc_position(off.state()));
}

std::string load_error(const std::string& name, const std::string& replacement) {
  std::ifstream f(shipped());
  std::stringstream s;
  s << f.rdbuf();
  const std::string text = s.str();
  const std::string out = std::regex_replace(text, std::regex(R"(\ncoupling = true[^\n]*)"), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "the shipped file has no 'coupling = true' line";
  const auto p = std::filesystem::temp_directory_path() / ("ttlsim_test_tm_coupling_" + name + ".toml");
  std::ofstream(p) << out;
  try {
    ttlsim::load_parameters(p);
  } catch (const ttlsim::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(TmCoupling, LoaderRequiresABoolean) {
  for (const auto& [name, line] : {std::pair{"missing", ""}, std::pair{"number", "\ncoupling = 1"},
                                   std::pair{"string", "\ncoupling = \"true\""}}) {
    const std::string msg = load_error(name, line);
    EXPECT_NE(msg.find("'test_mass.coupling'"), std::string::npos) << name << ": " << msg;
    EXPECT_NE(msg.find("true or false"), std::string::npos) << name << ": " << msg;
  }
}

}  // namespace
