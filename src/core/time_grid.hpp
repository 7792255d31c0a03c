#pragma once
// A regular time grid t_k = t0 + k·dt, k = 0 … size−1.
#include <cstddef>

namespace ttlsim {

struct TimeGrid {
  double t0 = 0.0;  // [s]
  double dt = 1.0;  // [s]
  std::size_t size = 0;

  double time(std::size_t k) const { return t0 + static_cast<double>(k) * dt; }
  double fs() const { return 1.0 / dt; }
  double duration() const { return static_cast<double>(size) * dt; }
  double t_end() const { return size == 0 ? t0 : time(size - 1); }

  static TimeGrid from_rate(double t0, double fs, std::size_t size) { return {t0, 1.0 / fs, size}; }
};

}  // namespace ttlsim
