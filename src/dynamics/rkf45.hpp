#pragma once
// Fixed-step Runge–Kutta–Fehlberg 4(5) on fixed-size Eigen vectors (paper App. A: "RKF45").
//
// Same Butcher table as SUNDIALS ARKODE_FEHLBERG_6_4_5 (Fehlberg 1969, Table III), propagating the
// same solution ARKODE propagates: the 5th-order weights b (ARKODE's q = 5; the 4th-order d are only
// its error embedding, unused at a fixed step). Stage and solution sums are accumulated in ARKODE's
// order (Σ_j (h·a_ij)·k_j first, then + y), so both paths agree to rounding.
#include <utility>

namespace ttlsim::dynamics {

namespace fehlberg45 {
inline constexpr double c2 = 1.0 / 4.0, c3 = 3.0 / 8.0, c4 = 12.0 / 13.0, c5 = 1.0, c6 = 1.0 / 2.0;
inline constexpr double a21 = 1.0 / 4.0;
inline constexpr double a31 = 3.0 / 32.0, a32 = 9.0 / 32.0;
inline constexpr double a41 = 1932.0 / 2197.0, a42 = -7200.0 / 2197.0, a43 = 7296.0 / 2197.0;
inline constexpr double a51 = 439.0 / 216.0, a52 = -8.0, a53 = 3680.0 / 513.0, a54 = -845.0 / 4104.0;
inline constexpr double a61 = -8.0 / 27.0, a62 = 2.0, a63 = -3544.0 / 2565.0, a64 = 1859.0 / 4104.0,
                        a65 = -11.0 / 40.0;
inline constexpr double b1 = 16.0 / 135.0, b2 = 0.0, b3 = 6656.0 / 12825.0, b4 = 28561.0 / 56430.0,
                        b5 = -9.0 / 50.0, b6 = 2.0 / 55.0;
}  // namespace fehlberg45

// One step y(t) → y(t + h) of dy/dt = f(t, y); f returns the derivative by value.
template <class Vec, class F>
Vec rkf45_step(F&& f, double t, const Vec& y, double h) {
  using namespace fehlberg45;
  const Vec k1 = f(t, y);
  const Vec k2 = f(t + c2 * h, Vec((h * a21) * k1 + y));
  const Vec k3 = f(t + c3 * h, Vec((h * a31) * k1 + (h * a32) * k2 + y));
  const Vec k4 = f(t + c4 * h, Vec((h * a41) * k1 + (h * a42) * k2 + (h * a43) * k3 + y));
  const Vec k5 = f(t + c5 * h, Vec((h * a51) * k1 + (h * a52) * k2 + (h * a53) * k3 + (h * a54) * k4 + y));
  const Vec k6 = f(t + c6 * h, Vec((h * a61) * k1 + (h * a62) * k2 + (h * a63) * k3 + (h * a64) * k4 +
                                   (h * a65) * k5 + y));
  return Vec((h * b1) * k1 + (h * b2) * k2 + (h * b3) * k3 + (h * b4) * k4 + (h * b5) * k5 + (h * b6) * k6 +
             y);
}

}  // namespace ttlsim::dynamics
