#pragma once
// Equations of motion of one spacecraft: attitude (paper Eq. eom-sc-attitude), both MOSAs
// (Eq. eom-mosa-attitude), translation relative to the ideal orbit, and the two test masses
// relative to their housings (textbook rotating-frame form; coupling terms of Results: Exp. 2).
// Inputs are held constant over each physics step; see docs/physics-model/dynamics.md.
#include <array>

#include "core/parameters.hpp"
#include "dynamics/frames.hpp"
#include "dynamics/plant_state.hpp"

namespace ttlsim::dynamics {

// Forces and torques applied during one step (held: zero-order hold over the step).
struct ActuationInput {
  Vec3 thrust_force = Vec3::Zero();   // Σ f_B from the micro-propulsion, B [N]
  Vec3 thrust_torque = Vec3::Zero();  // Σ t_B, B [N·m]
  std::array<Vec3, n_mosa_per_sc> mosa_torque = {Vec3::Zero(), Vec3::Zero()};  // Σ t_Hi^rel, H_i [N·m]
  // Electrostatic (GRS) force on TM i, H_i [N]; its reaction acts on the spacecraft.
  std::array<Vec3, n_mosa_per_sc> tm_force = {Vec3::Zero(), Vec3::Zero()};
};

// Orbital quantities at the start of the step (from orbits/, passed in as plain values).
struct OrbitInput {
  Vec3 omega_OJ = Vec3::Zero();                           // ω_O/J^J [rad/s]
  Vec3 omega_dot_OJ = Vec3::Zero();                       // ω̇_O/J^J [rad/s²]
  Mat3 T_OJ = Mat3::Identity();                           // J components → O components
  double breathing_angle = 3.14159265358979323846 / 3.0;  // φ_b [rad]
};

// Sines and cosines of the 9 attitude angles at the start of a step, the expansion points of
// sin_cos_near: spacecraft (Θ, H, Φ), then per MOSA (θ_i, η_i, φ_b^± + φ_i).
struct AngleCache {
  std::array<double, 9> angle{};
  std::array<SinCos, 9> trig{};
};

// Everything the right-hand side needs during one step, computed once per step.
struct StepInputs {
  double t0 = 0.0;                                     // start of the step [s]
  Vec3 omega_O = Vec3::Zero();                         // ω_O/J^O = T_OJ ω_O/J^J at t0 [rad/s]
  Vec3 omega_dot_O = Vec3::Zero();                     // T_OJ ω̇_O/J^J = d/dt ω_O/J^O [rad/s²]
  std::array<double, n_mosa_per_sc> half_breathing{};  // φ_b^± [rad]
  ActuationInput act;
  AngleCache angles;
};

struct DynamicsOptions {
  // The two test-mass coupling terms named in Results: Exp. 2: the spacecraft acceleration
  // −Σf_B/m_B and the Euler term −ω̇ × r_H/B. Off: the TMs do not see the spacecraft's motion.
  // The terms are applied when both this and PlantParameters::test_mass.coupling (params file,
  // scenario key dynamics.tm_coupling) are true.
  bool tm_coupling = true;
};

// M·v for a constant 3×3 matrix M (an inertia or its inverse). A diagonal M (the bodies of
// params/lisa.toml, principal axes along the frame axes) is applied through its diagonal only: the
// dense product's off-diagonal terms are exact zeros, and adding a zero leaves a nonzero sum
// unchanged, so both branches give the same values (a zero result may differ only in its sign).
class ConstantMatrix {
 public:
  explicit ConstantMatrix(const Mat3& m) : m_(m), diagonal_(m == Mat3(m.diagonal().asDiagonal())) {}
  Vec3 operator*(const Vec3& v) const {
    if (diagonal_) return m_.diagonal().cwiseProduct(v);
    return m_ * v;
  }

 private:
  Mat3 m_;
  bool diagonal_;
};

class SpacecraftDynamics {
 public:
  explicit SpacecraftDynamics(const PlantParameters& p, DynamicsOptions options = {});

  // The step's inputs, with the angle cache expanded about the state x0 at t0.
  static StepInputs step_inputs(double t0, const ActuationInput& act, const OrbitInput& orbit,
                                const PlantState& x0);

  // dx/dt at time t in the step described by `in` (ω_O/J^O varies linearly over the step with the
  // held ω̇_O/J^O; forces and torques are held).
  PlantState derivative(const StepInputs& in, double t, const PlantState& x) const;

  const PlantParameters& parameters() const { return p_; }
  const DynamicsOptions& options() const { return options_; }
  // r_H/B of MOSA `local` in B [m].
  const Vec3& housing(std::size_t local) const { return r_h_[local]; }

 private:
  PlantParameters p_;
  DynamicsOptions options_;
  ConstantMatrix i_sc_, i_mo_, inv_i_sc_, inv_i_mo_;
  std::array<Vec3, n_mosa_per_sc> r_h_;
};

}  // namespace ttlsim::dynamics
