#include "orbits/static_orbits.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ttlsim::orbits {

StaticOrbits::StaticOrbits(double arm_length, const Vec3& centre, const Vec3& u, const Vec3& w)
    : L_(arm_length) {
  if (!(arm_length > 0.0)) throw InputError("static orbits: arm_length must be > 0 m");
  if (std::abs(u.norm() - 1.0) > 1e-12 || std::abs(w.norm() - 1.0) > 1e-12 || std::abs(u.dot(w)) > 1e-12)
    throw InputError("static orbits: the plane vectors u, w must be orthonormal");
  const double r = arm_length / std::sqrt(3.0);
  for (int k = 1; k <= 3; ++k) {
    const double th = 2.0 * constants::pi * (k - 1) / 3.0;
    x_.sc(k) = centre + r * (std::cos(th) * u + std::sin(th) * w);
  }
}

Vec3 StaticOrbits::position(int sc, double) const {
  if (sc < 1 || sc > 3) throw Error("static orbits: spacecraft index " + std::to_string(sc) + " not in 1..3");
  return x_.sc(sc);
}

std::string StaticOrbits::description() const {
  return "static equal-arm constellation (L = " + std::to_string(L_) + " m)";
}

}  // namespace ttlsim::orbits
