#pragma once
// The Orbits interface (paper: Methods: Dynamics, Methods: TDI, App. G).
//
// Times are in seconds of the simulation's time coordinate (TCB seconds since the orbit's t0 for
// file-based orbits). Spacecraft are numbered 1, 2, 3; links/MOSAs use ttlsim::Mosa (paper order).
// Vectors are expressed in the inertial frame J (ICRS/ecliptic barycentric axes), SI units.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/indexing.hpp"
#include "core/time_grid.hpp"

namespace ttlsim::orbits {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Position, velocity and acceleration of one spacecraft at one time [m, m/s, m/s²], frame J.
struct State {
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 a = Vec3::Zero();
};

// τ_ij and τ̇_ij of the six links on a time grid (paper link order), as produced by link_series().
struct LinkSeries {
  PerMosa<std::vector<double>> ltt;       // [s]
  PerMosa<std::vector<double>> ltt_rate;  // [s/s]
};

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

  // --- additions (docs/physics-model/orbits.md) -------------------------------------------------
  // Position, velocity and acceleration together (one interpolation instead of three).
  virtual State state(int sc, double t) const;
  // What these orbits are (kind, file), for error messages and provenance.
  virtual std::string description() const { return "orbits"; }
  // InputError naming description() and both ranges unless [t0, t1] ⊂ [t_begin, t_end].
  void require_range(double t0, double t1) const;

  // Vector versions on a whole time grid (a day at 16 Hz is 1.4 M samples × 6 links). Derived
  // classes share the work between samples and links; the values equal the scalar calls to the
  // iteration tolerance (docs/physics-model/orbits.md).
  virtual LinkSeries link_series(const TimeGrid& grid) const;
  PerSc<std::vector<double>> breathing_angles(const TimeGrid& grid) const;

 protected:
  // InputError unless t_begin() ≤ t ≤ t_end(); `what` names the quantity evaluated.
  void check_time(double t, const char* what) const;
};

}  // namespace ttlsim::orbits
