#pragma once
// Analytic Keplerian orbits of the three spacecraft (the LISA Orbits
// `KeplerianOrbits` model, flexing minimised to second order in α = L/(2a)). Each spacecraft is on
// an exact heliocentric Kepler ellipse, so positions, velocities and accelerations are analytic
// (Kepler's equation solved by Newton); light travel times come from GeometricLtt.
#include "core/constants.hpp"
#include "orbits/geometric_ltt.hpp"

namespace ttlsim::orbits {

struct KeplerianParameters {
  double arm_length = constants::arm_length;  // nominal L [m]
  double semi_major_axis = constants::au;     // a [m]
  double lambda1 = 0.0;                       // orientation: rotation of sc 1's orbit about z [rad]
  double m1 = 0.0;                            // mean anomaly of sc 1 at t_init [rad]
  double t_init = 0.0;                        // epoch of m1 [s]
  bool shapiro = false;                       // add the Sun's Shapiro delay to τ_ij
};

class KeplerianOrbits final : public GeometricLtt {
 public:
  explicit KeplerianOrbits(const KeplerianParameters& p = {});

  double t_begin() const override;
  double t_end() const override;
  Vec3 position(int sc, double t) const override { return state(sc, t).x; }
  Vec3 velocity(int sc, double t) const override { return state(sc, t).v; }
  Vec3 acceleration(int sc, double t) const override { return state(sc, t).a; }
  State state(int sc, double t) const override;
  std::string description() const override;

  const KeplerianParameters& parameters() const { return p_; }
  double eccentricity() const { return e_; }
  double inclination() const { return inc_; }                 // [rad]
  double mean_motion() const { return n_; }                   // [rad/s]
  double period() const { return 2.0 * constants::pi / n_; }  // [s]

 protected:
  State light_time_state(int sc, double t) const override { return kepler_state(sc, t); }

 private:
  State kepler_state(int sc, double t) const;
  KeplerianParameters p_;
  double e_ = 0.0, inc_ = 0.0, n_ = 0.0;
  double cos_i_ = 1.0, sin_i_ = 0.0, sqrt_1me2_ = 1.0;
  PerSc<double> theta_, cos_lambda_, sin_lambda_;  // θ_k and the rotation λ_k = λ_1 + θ_k
};

}  // namespace ttlsim::orbits
