#pragma once
// A rigid, motionless equal-arm constellation for tests: fixed positions on an equilateral triangle
// of side L, τ_ij = L/c exactly, τ̇_ij = 0, breathing angles π/3, ω_O/J = ω̇_O/J = 0.
#include <limits>

#include "core/constants.hpp"
#include "orbits/orbits.hpp"

namespace ttlsim::orbits {

class StaticOrbits final : public Orbits {
 public:
  // Triangle centred at `centre`, in the plane spanned by the orthonormal u and w; spacecraft k at
  // centre + (L/√3)(cos θ_k u + sin θ_k w), θ_k = 2π(k−1)/3.
  explicit StaticOrbits(double arm_length = constants::arm_length,
                        const Vec3& centre = Vec3(constants::au, 0, 0), const Vec3& u = Vec3::UnitX(),
                        const Vec3& w = Vec3::UnitY());

  double t_begin() const override { return -std::numeric_limits<double>::infinity(); }
  double t_end() const override { return std::numeric_limits<double>::infinity(); }
  Vec3 position(int sc, double t) const override;
  Vec3 velocity(int, double) const override { return Vec3::Zero(); }
  Vec3 acceleration(int, double) const override { return Vec3::Zero(); }
  double ltt(Mosa, double) const override { return L_ / constants::c; }
  double ltt_rate(Mosa, double) const override { return 0.0; }
  std::string description() const override;
  double arm_length() const { return L_; }

 private:
  double L_;
  PerSc<Vec3> x_;
};

}  // namespace ttlsim::orbits
