// Test-mass IFO and GRS readouts: the TM position is read in the MOSA frame, the IFO along the
// telescope axis (±30° from the B x-axis at nominal breathing), noise adds, angles are noise only.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/frames.hpp"
#include "sensing/test_mass_sensors.hpp"

namespace {

using namespace ttlsim::sensing;
using ttlsim::dynamics::PlantState;
using ttlsim::dynamics::Vec3;

TEST(TestMassSensors, IfoReadsAlongTheTelescopeAxis) {
  // A TM displaced by 1 nm along each MOSA's nominal pointing direction in B reads 1 nm on its IFO
  // and nothing across; a displacement along B z reads on GRS z only.
  for (std::size_t i = 0; i < 2; ++i) {
    const double a = i == 0 ? M_PI / 6.0 : -M_PI / 6.0;
    PlantState x = PlantState::Zero();
    ttlsim::dynamics::tm_position(x, i) = 1e-9 * Vec3(std::cos(a), std::sin(a), 0.0) + Vec3(0.0, 0.0, 2e-9);
    const TestMassReadout r = test_mass_readout(x, i, M_PI / 3.0);
    EXPECT_NEAR(r.ifo_x, 1e-9, 1e-24);
    EXPECT_NEAR(r.grs(0), 1e-9, 1e-24);
    EXPECT_NEAR(r.grs(1), 0.0, 1e-24);
    EXPECT_NEAR(r.grs(2), 2e-9, 1e-24);
    EXPECT_EQ(r.ifo_eta, 0.0);
    EXPECT_EQ(r.grs_theta, 0.0);
  }
}

TEST(TestMassSensors, MosaRotationAndBreathingRotateTheReadout) {
  PlantState x = PlantState::Zero();
  ttlsim::dynamics::tm_position(x, 1) = Vec3(1e-9, -2e-9, 0.5e-9);
  ttlsim::dynamics::mosa_alpha(x, 1) = Vec3(1e-3, -2e-3, 3e-3);
  const double phib = 1.04;
  const TestMassReadout r = test_mass_readout(x, 1, phib);
  const Vec3 expected =
      ttlsim::dynamics::T_HB(Vec3(1e-3, -2e-3, 3e-3), -0.5 * phib) * Vec3(1e-9, -2e-9, 0.5e-9);
  EXPECT_LE((r.grs - expected).norm(), 1e-24);
  EXPECT_EQ(r.ifo_x, r.grs(0));
  EXPECT_NEAR(r.grs.norm(), Vec3(1e-9, -2e-9, 0.5e-9).norm(), 1e-24);  // a rotation
}

TEST(TestMassSensors, NoiseSamplesAdd) {
  PlantState x = PlantState::Zero();
  ttlsim::dynamics::tm_position(x, 0) = Vec3(3e-9, 0.0, 0.0);
  TestMassNoise n;
  n.ifo_x = 1e-12;
  n.ifo_eta = 2e-9;
  n.ifo_phi = -2e-9;
  n.grs = Vec3(1e-9, -1e-9, 3e-9);
  n.grs_theta = 1.2e-7;
  const TestMassReadout clean = test_mass_readout(x, 0, M_PI / 3.0);
  const TestMassReadout r = test_mass_readout(x, 0, M_PI / 3.0, n);
  EXPECT_EQ(r.ifo_x, clean.ifo_x + 1e-12);
  EXPECT_EQ(r.ifo_eta, 2e-9);
  EXPECT_EQ(r.ifo_phi, -2e-9);
  EXPECT_EQ(r.grs, clean.grs + n.grs);
  EXPECT_EQ(r.grs_theta, 1.2e-7);
}

}  // namespace
