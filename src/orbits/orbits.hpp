#pragma once
// The Orbits interface (paper: Methods: Dynamics, Methods: TDI, App. G).
//
// Times are in seconds of the simulation's time coordinate (TCB seconds since the orbit's t0 for
// file-based orbits). Spacecraft are numbered 1, 2, 3; links/MOSAs use ttlsim::Mosa (paper order).
// Vectors are expressed in the inertial frame J (ICRS/ecliptic barycentric axes), SI units.
#include <Eigen/Core>

#include "core/indexing.hpp"

namespace ttlsim::orbits {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

class Orbits {
 public:
  virtual ~Orbits() = default;

  // Valid time range [t_begin, t_end] in seconds; evaluating outside it throws InputError.
  virtual double t_begin() const = 0;
  virtual double t_end() const = 0;

  virtual Vec3 position(int sc, double t) const = 0;      // [m]
  virtual Vec3 velocity(int sc, double t) const = 0;      // [m/s]
  virtual Vec3 acceleration(int sc, double t) const = 0;  // [m/s²]

  // τ_ij(t): travel time of the light received at spacecraft i at time t, emitted by j [s].
  virtual double ltt(Mosa link, double t) const = 0;
  // dτ_ij/dt [s/s] (analytic or from the smooth interpolant; never finite differences of data).
  virtual double ltt_rate(Mosa link, double t) const = 0;

  // Breathing angle φ_b,i(t): angle between the two arms at spacecraft i [rad] (≈ π/3).
  double breathing_angle(int sc, double t) const;

  // Orbital (target-attitude) frame O_i: x along the bisector of the two arm directions at i,
  // z normal to the constellation plane, y towards the left MOSA's arm, so that the left MOSA
  // (12, 23, 31) points along R_z(+φ_b/2)·x and the right one along R_z(−φ_b/2)·x in O.
  // Returns T_OJ: the matrix mapping J components to O components (rows are O's axes in J).
  Mat3 frame_O(int sc, double t) const;
  // Angular velocity ω_O/J of frame O_i relative to J, expressed in J [rad/s], and its derivative.
  Vec3 omega_OJ(int sc, double t) const;
  Vec3 omega_dot_OJ(int sc, double t) const;

  // Unit vector from spacecraft i towards spacecraft j at time t (instantaneous positions), J frame.
  Vec3 arm_direction(Mosa m, double t) const;
};

}  // namespace ttlsim::orbits
