#pragma once
// Rotations the dynamics tests build by hand, independently of dynamics/rotations.hpp's factories.
#include <cmath>

#include "dynamics/rotations.hpp"

namespace ttlsim::testing {

// Passive rotation about the unit axis u by the angle a (maps old-frame to new-frame components).
inline dynamics::Mat3 passive_axis_angle(const dynamics::Vec3& u, double a) {
  return std::cos(a) * dynamics::Mat3::Identity() - std::sin(a) * dynamics::skew(u) +
         (1.0 - std::cos(a)) * u * u.transpose();
}

}  // namespace ttlsim::testing
