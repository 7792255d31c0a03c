// Spacecraft attitude EOM (paper Eq. eom-sc-attitude) against physics it must obey: conservation of
// the inertial angular momentum of a torque-free body seen from a rotating orbital frame, the
// analytic precession of a symmetric top, and θ = T t²/(2I) under a constant torque.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "axis_angle.hpp"
#include "core/error.hpp"
#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

ttlsim::PlantParameters plant_with_inertia(const Mat3& inertia) {
  ttlsim::PlantParameters p;
  p.spacecraft.mass = 2000.0;
  p.spacecraft.inertia = inertia;
  p.mosa.inertia = Eigen::Vector3d(4.0, 6.0, 6.0).asDiagonal();
  p.mosa.housing_radius = 0.6;
  p.mosa.housing_z = 0.0;
  p.test_mass.mass = 1.928;
  p.test_mass.side = 0.046;
  p.test_mass.stiffness = 0.0;
  return p;
}

using ttlsim::testing::passive_axis_angle;

// A spacecraft in an orbital frame O rotating uniformly at |Ω| about the fixed axis n (J = O at t=0).
struct RotatingFrame {
  Vec3 n;
  double rate;
  OrbitInput at(double t) const {
    OrbitInput o;
    o.omega_OJ = rate * n;
    o.omega_dot_OJ = Vec3::Zero();
    o.T_OJ = passive_axis_angle(n, rate * t);
    return o;
  }
};

// Inertial angular momentum R_JB · I · (ω + Ω), with R_JB = (T_BO T_OJ)ᵀ.
Vec3 inertial_momentum(const SpacecraftPlant& plant, const OrbitInput& o) {
  const PlantState& x = plant.state();
  const Mat3 t_bj = T_BO(sc_alpha(x)) * o.T_OJ;
  const Vec3 omega_b = t_bj * o.omega_OJ;
  return t_bj.transpose() * (plant.dynamics().parameters().spacecraft.inertia * (sc_omega(x) + omega_b));
}

// Sets up body rate ω_tot (total, in B) and attitude α0, and a frame rotation axis along L.
RotatingFrame start_spinning(SpacecraftPlant& plant, const Vec3& alpha0, const Vec3& w_total, double rate) {
  const Mat3& inertia = plant.dynamics().parameters().spacecraft.inertia;
  const Mat3 t_bj0 = T_BO(alpha0);  // T_OJ(0) = 1
  const Vec3 l_j = t_bj0.transpose() * (inertia * w_total);
  RotatingFrame frame{l_j.normalized(), rate};
  PlantState x = PlantState::Zero();
  sc_alpha(x) = alpha0;
  sc_omega(x) = w_total - t_bj0 * (rate * frame.n);
  plant.reset(x);
  return frame;
}

TEST(Attitude, TorqueFreeInertialMomentumIsConservedInARotatingFrame) {
  // Non-diagonal inertia: principal axes tilted from B so all four orbital-frame terms act.
  const Mat3 tilt = cardan_matrix(Vec3(0.15, -0.1, 0.2));
  const Mat3 inertia = tilt.transpose() * Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal() * tilt;
  ASSERT_GT(std::abs(inertia(0, 1)), 10.0);
  SpacecraftPlant plant(plant_with_inertia(inertia));
  // Nutating spin (ω not along a principal axis) about a momentum axis that O rotates about.
  const RotatingFrame frame = start_spinning(plant, Vec3(0.05, -0.04, 0.3), Vec3(0.002, -0.0015, 0.01), 1e-3);
  const Vec3 l0 = inertial_momentum(plant, frame.at(0.0));
  double max_rel = 0.0, max_h = 0.0, max_omega_b = 0.0;
  const ActuationInput none;
  const long n = static_cast<long>(1e4 * 16);
  for (long k = 0; k < n; ++k) {
    const OrbitInput o = frame.at(plant.time());
    plant.step(none, o);
    const OrbitInput o1 = frame.at(plant.time());
    max_rel = std::max(max_rel, (inertial_momentum(plant, o1) - l0).norm() / l0.norm());
    max_h = std::max(max_h, std::abs(sc_alpha(plant.state())(1)));
    max_omega_b = std::max(max_omega_b, sc_omega(plant.state()).norm());
  }
  EXPECT_LE(max_rel, 1e-10);
  EXPECT_GT(plant.time(), 9999.0);
  // The body tumbled (Φ swept many turns, the nutation moved H) yet stayed clear of gimbal lock.
  EXPECT_GT(std::abs(sc_alpha(plant.state())(2)), 50.0);
  EXPECT_GT(max_h, 0.05);
  EXPECT_LT(max_h, 1.0);
  RecordProperty("max_relative_momentum_error", std::to_string(max_rel));
  std::printf("torque-free, rotating O: max |ΔL|/|L| = %.3e over 1e4 s (max |H| = %.3f rad)\n", max_rel,
              max_h);
}

TEST(Attitude, SymmetricTopPrecessesAtTheAnalyticRate) {
  // I1 = I2: in the body, the total rate's transverse part turns at λ = (I3 − I1) ω3 / I1 and ω3 is
  // constant; in inertial space the symmetry axis cones about L at |L| / I1.
  const double i1 = 1800.0, i3 = 2600.0;
  SpacecraftPlant plant(plant_with_inertia(Eigen::Vector3d(i1, i1, i3).asDiagonal()));
  const Vec3 w0(0.0015, 0.0, 0.01);
  const RotatingFrame frame = start_spinning(plant, Vec3(0.02, 0.03, 0.1), w0, 1e-3);
  const double lambda = (i3 - i1) * w0(2) / i1;
  const Vec3 l_j = frame.n * Vec3(i1 * w0(0), i1 * w0(1), i3 * w0(2)).norm();
  const double cone_rate = l_j.norm() / i1;
  const ActuationInput none;
  Vec3 z_prev = Vec3::Zero();
  double cone_angle = 0.0;
  const long n = 2000 * 16;
  for (long k = 0; k <= n; ++k) {
    const OrbitInput o = frame.at(plant.time());
    const Mat3 t_bj = T_BO(sc_alpha(plant.state())) * o.T_OJ;
    const Vec3 w_tot = sc_omega(plant.state()) + t_bj * o.omega_OJ;
    const double t = plant.time();
    EXPECT_NEAR(w_tot(2), w0(2), 1e-15);
    EXPECT_NEAR(w_tot(0), w0(0) * std::cos(lambda * t), 1e-13 * w0(0) * (1.0 + t)) << t;
    EXPECT_NEAR(w_tot(1), w0(0) * std::sin(lambda * t), 1e-13 * w0(0) * (1.0 + t)) << t;
    // Body z-axis in J, projected perpendicular to L: accumulate the angle it turns through.
    const Vec3 z = t_bj.transpose() * Vec3::UnitZ();
    const Vec3 zp = z - z.dot(frame.n) * frame.n;
    if (k > 0) cone_angle += std::atan2(z_prev.cross(zp).dot(frame.n), z_prev.dot(zp));
    z_prev = zp;
    if (k < n) plant.step(none, o);
  }
  EXPECT_NEAR(cone_angle / 2000.0, cone_rate, 1e-12 * cone_rate);
  std::printf("symmetric top: body rate λ = %.6e rad/s, space cone %.9e vs analytic %.9e rad/s\n", lambda,
              cone_angle / 2000.0, cone_rate);
}

TEST(Attitude, ConstantTorqueAboutEachPrincipalAxisGivesQuadraticAngle) {
  const Vec3 moments(1800.0, 1900.0, 2600.0);
  for (int axis = 0; axis < 3; ++axis) {
    SpacecraftPlant plant(plant_with_inertia(moments.asDiagonal()));
    ActuationInput act;
    act.thrust_torque(axis) = 1e-6;  // N·m, 1000 s → ~2.7e-4 rad
    const OrbitInput still;
    for (int k = 0; k < 1000 * 16; ++k) plant.step(act, still);
    const double t = plant.time();
    const double expected = act.thrust_torque(axis) * t * t / (2.0 * moments(axis));
    EXPECT_NEAR(sc_alpha(plant.state())(axis), expected, 1e-9 * expected) << "axis " << axis;
    EXPECT_NEAR(sc_omega(plant.state())(axis), act.thrust_torque(axis) * t / moments(axis),
                1e-12 * act.thrust_torque(axis) * t / moments(axis));
  }
}

TEST(Attitude, SmallConstantTorquesOnAllAxesGiveQuadraticAngles) {
  // Small angles (~1e-10 rad): the non-linear couplings are ~1e-10 relative.
  const Vec3 moments(1800.0, 1900.0, 2600.0);
  SpacecraftPlant plant(plant_with_inertia(moments.asDiagonal()));
  ActuationInput act;
  act.thrust_torque = Vec3(2e-12, -3e-12, 1.5e-12);
  const OrbitInput still;
  for (int k = 0; k < 300 * 16; ++k) plant.step(act, still);
  const double t = plant.time();
  for (int axis = 0; axis < 3; ++axis) {
    const double expected = act.thrust_torque(axis) * t * t / (2.0 * moments(axis));
    EXPECT_NEAR(sc_alpha(plant.state())(axis), expected, 1e-9 * std::abs(expected)) << "axis " << axis;
  }
}

TEST(Attitude, OrbitalFrameRotationAloneLeavesAnInertiallyFixedBodyAtRest) {
  // A body not rotating inertially (ω + Ω = 0) stays so: its attitude w.r.t. O turns backwards at −Ω.
  SpacecraftPlant plant(plant_with_inertia(Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal()));
  const double rate = 2e-7;  // ~ one turn per year
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(0.0, 0.0, -rate);
  plant.reset(x);
  OrbitInput o;
  o.omega_OJ = Vec3(0.0, 0.0, rate);
  for (int k = 0; k < 16 * 3600; ++k) plant.step({}, o);
  EXPECT_NEAR(sc_alpha(plant.state())(2), -rate * plant.time(), 1e-12 * rate * plant.time());
  EXPECT_LE(sc_omega(plant.state()).head<2>().norm(), 1e-25);
}

TEST(Attitude, DivergenceTowardsGimbalLockIsANumericalError) {
  SpacecraftPlant plant(plant_with_inertia(Eigen::Vector3d(1800.0, 1900.0, 2600.0).asDiagonal()));
  PlantState x = PlantState::Zero();
  sc_omega(x) = Vec3(0.0, 0.5, 0.0);  // pitching at 0.5 rad/s reaches H = 1.4 rad within 3 s
  plant.reset(x);
  EXPECT_THROW(for (int k = 0; k < 16 * 10; ++k) plant.step({}, {}), ttlsim::NumericalError);
  EXPECT_LT(plant.time(), 3.0);
}

}  // namespace
