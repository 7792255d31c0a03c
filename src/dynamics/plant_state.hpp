#pragma once
// The state of one spacecraft's plant: a fixed-size vector of 36 entries (SI units).
//
//   index   block                   frame  meaning
//   0–2     sc_alpha                —      α_B/O = (Θ, H, Φ): spacecraft Cardan angles w.r.t. O [rad]
//   3–5     sc_omega                B      ω_B/O^B: spacecraft rate relative to O [rad/s]
//   6–8     sc_position             O      position of B relative to its ideal orbit (origin of O) [m]
//   9–11    sc_velocity             O      its rate of change in O [m/s]
//   12–14   mosa_alpha(0)           —      (θ_1, η_1, φ_1): left MOSA jitter about its nominal opening [rad]
//   15–17   mosa_omega(0)           H_1    ω_H1/B^H1 [rad/s]
//   18–20   mosa_alpha(1)           —      (θ_2, η_2, φ_2): right MOSA [rad]
//   21–23   mosa_omega(1)           H_2    ω_H2/B^H2 [rad/s]
//   24–26   tm_position(0)          B      TM 1 centre relative to its housing centre H_1 [m]
//   27–29   tm_velocity(0)          B      its rate of change in B [m/s]
//   30–32   tm_position(1)          B      TM 2 [m]
//   33–35   tm_velocity(1)          B      [m/s]
//
// Test-mass rotations are ideally suspended (each TM keeps its housing's attitude), so they carry
// no state. The named accessors below are the only place the offsets appear.
#include <Eigen/Core>
#include <cstddef>

namespace ttlsim::dynamics {

inline constexpr int n_state = 36;
using PlantState = Eigen::Matrix<double, n_state, 1>;

namespace layout {
inline constexpr int sc_alpha = 0;
inline constexpr int sc_omega = 3;
inline constexpr int sc_position = 6;
inline constexpr int sc_velocity = 9;
constexpr int mosa_alpha(std::size_t i) { return 12 + 6 * static_cast<int>(i); }
constexpr int mosa_omega(std::size_t i) { return 15 + 6 * static_cast<int>(i); }
constexpr int tm_position(std::size_t i) { return 24 + 6 * static_cast<int>(i); }
constexpr int tm_velocity(std::size_t i) { return 27 + 6 * static_cast<int>(i); }
}  // namespace layout

// Named 3-vector views into a state (or its time derivative, which has the same layout).
template <class V>
auto sc_alpha(V&& x) {
  return x.template segment<3>(layout::sc_alpha);
}
template <class V>
auto sc_omega(V&& x) {
  return x.template segment<3>(layout::sc_omega);
}
template <class V>
auto sc_position(V&& x) {
  return x.template segment<3>(layout::sc_position);
}
template <class V>
auto sc_velocity(V&& x) {
  return x.template segment<3>(layout::sc_velocity);
}
template <class V>
auto mosa_alpha(V&& x, std::size_t i) {
  return x.template segment<3>(layout::mosa_alpha(i));
}
template <class V>
auto mosa_omega(V&& x, std::size_t i) {
  return x.template segment<3>(layout::mosa_omega(i));
}
template <class V>
auto tm_position(V&& x, std::size_t i) {
  return x.template segment<3>(layout::tm_position(i));
}
template <class V>
auto tm_velocity(V&& x, std::size_t i) {
  return x.template segment<3>(layout::tm_velocity(i));
}

}  // namespace ttlsim::dynamics
