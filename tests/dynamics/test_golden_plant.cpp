// The whole plant EOM against an independent implementation: scipy DOP853 (rtol 1e-13) integrating
// the same physics written separately in numpy (scipy rotations, E solved numerically, the
// spacecraft attitude in Euler's total-rate form; tests/dynamics/golden_plant.py), with large angles
// and rates so every coupling term counts, all inputs on, and an accelerating orbital-frame rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

// DOP853, rtol 1e-13, state after 20.0 s (tests/dynamics/golden_plant.py)
const double golden_x0[36] = {0.10000000000000001,
                              -0.050000000000000003,
                              0.20000000000000001,
                              0.001,
                              -0.002,
                              0.0015,
                              0.01,
                              -0.02,
                              0.0050000000000000001,
                              0.0001,
                              0.00020000000000000001,
                              -0.0001,
                              0.02,
                              -0.029999999999999999,
                              0.050000000000000003,
                              0.002,
                              -0.001,
                              0.0030000000000000001,
                              -0.01,
                              0.040000000000000001,
                              -0.02,
                              -0.001,
                              0.002,
                              -0.002,
                              0.001,
                              -0.002,
                              0.00050000000000000001,
                              0.0001,
                              -0.0001,
                              0.00020000000000000001,
                              -0.00050000000000000001,
                              0.001,
                              -0.001,
                              -0.00020000000000000001,
                              0.0001,
                              0.0001};
const double golden_x1[36] = {
    0.11832291850481186,    -0.093061645045171643,   0.22525055433745014,    0.0010117122949765466,
    -0.0020059545959822292, 0.0014732412090458506,   0.012263792978055155,   -0.016146602855194911,
    0.0032714590732490709,  0.00012625983386348229,  0.00018511916188529868, -7.2825078718147352e-05,
    0.063773888055295089,   -0.059781221313779297,   0.11754883837875023,    0.0026756374612389479,
    -0.0016926730445964001, 0.0038692256631711877,   -0.036167661235255368,  0.082332128655912662,
    -0.055346047175886204,  -0.0013970981016118223,  0.002315421474336343,   -0.0014308930104244516,
    0.0041660331618887693,  -0.0029525413896880682,  0.0039410198681237357,  0.00021740302935412334,
    2.8867047479990256e-06, 0.00014171209400489003,  -0.003702954107595577,  0.0033733693686081954,
    0.0004967051059123896,  -0.00012046558992359396, 0.00013582095757976229, 4.8243048738117212e-05};

TEST(GoldenPlant, TwentySecondsAgreeWithScipy) {
  ttlsim::PlantParameters p;
  p.spacecraft.mass = 2000.0;
  const Mat3 tilt = cardan_matrix(Vec3(0.1, 0.2, -0.3));
  p.spacecraft.inertia = tilt.transpose() * Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal() * tilt;
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.5).asDiagonal();
  p.mosa.housing_radius = 0.6;
  p.mosa.housing_z = 0.05;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  p.test_mass.stiffness = -1e-6;
  ActuationInput u;
  u.thrust_force = Vec3(2e-3, -1e-3, 3e-3);
  u.thrust_torque = Vec3(1e-3, -2e-3, 1.5e-3);
  u.mosa_torque = {Vec3(1e-4, -2e-4, 3e-4), Vec3(-1e-4, 1e-4, 2e-4)};
  u.tm_force = {Vec3(1e-6, 2e-6, -1e-6), Vec3(-2e-6, 1e-6, 1e-6)};
  const Vec3 n = Vec3(0.2, -0.3, 1.0).normalized();
  const double a = 1e-3, b = 2e-6;
  for (Integrator integrator : {Integrator::rkf45, Integrator::arkode}) {
    SpacecraftPlant plant(p, {}, integrator);
    plant.reset(Eigen::Map<const PlantState>(golden_x0));
    while (plant.time() < 20.0) {
      const double t = plant.time();
      OrbitInput o;
      o.omega_OJ = (a + b * t) * n;
      o.omega_dot_OJ = b * n;
      const double angle = a * t + 0.5 * b * t * t;  // passive rotation of O about the fixed axis n
      o.T_OJ = std::cos(angle) * Mat3::Identity() - std::sin(angle) * skew(n) +
               (1.0 - std::cos(angle)) * n * n.transpose();
      o.breathing_angle = 1.05;
      plant.step(u, o);
    }
    ASSERT_EQ(plant.time(), 20.0);
    const PlantState ref = Eigen::Map<const PlantState>(golden_x1);
    double worst = 0.0;
    for (int k = 0; k < n_state; k += 3) {
      const double scale = ref.segment<3>(k).norm();
      const double err = (plant.state().segment<3>(k) - ref.segment<3>(k)).norm() / scale;
      EXPECT_LE(err, 1e-12) << "block at " << k;
      worst = std::max(worst, err);
    }
    std::printf("%s vs scipy DOP853 after 20 s: worst block relative difference %.2e\n",
                integrator == Integrator::rkf45 ? "RKF45" : "ARKODE", worst);
  }
}

}  // namespace
