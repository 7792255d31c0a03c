#pragma once
// Light travel times from spacecraft positions (LISA Orbits; paper Methods: TDI):
// τ_ij(t) solves c·τ = |x_i(t) − x_j(t − τ)| (+ the Shapiro delay of the Sun, optional), found by
// fixed-point iteration; τ̇_ij follows analytically by differentiating that relation.
#include "orbits/orbits.hpp"

namespace ttlsim::orbits {

class GeometricLtt : public Orbits {
 public:
  double ltt(Mosa link, double t) const override;
  double ltt_rate(Mosa link, double t) const override;
  LinkSeries link_series(const TimeGrid& grid) const override;
  bool shapiro() const { return shapiro_; }

  struct Solution {
    double tau = 0.0;   // [s]
    double rate = 0.0;  // [s/s]
  };
  // τ_ij and τ̇_ij at t given the receiver's state; tau_guess ≤ 0 starts from the instantaneous distance.
  Solution solve(Mosa link, double t, const State& receiver, double tau_guess) const;

 protected:
  explicit GeometricLtt(bool shapiro) : shapiro_(shapiro) {}
  // Position and velocity of a spacecraft for the light-time solution (the acceleration is not
  // used and may be left zero), without the range check of state(): emission times lie up to
  // ~10 s before t_begin() for the first samples, and implementations accept that margin.
  virtual State light_time_state(int sc, double t) const = 0;

 private:
  bool shapiro_;
};

}  // namespace ttlsim::orbits
