#include "closedloop/orbit_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ttlsim::closedloop {

dynamics::OrbitInput OrbitSampler::exact(const orbits::Orbits& orbits, int sc, double t) {
  dynamics::OrbitInput in;
  in.breathing_angle = orbits.breathing_angle(sc, t);
  in.T_OJ = orbits.frame_O(sc, t);
  in.omega_OJ = orbits.omega_OJ(sc, t);
  in.omega_dot_OJ = orbits.omega_dot_OJ(sc, t);
  return in;
}

OrbitSampler::OrbitSampler(const orbits::Orbits& orbits, int sc, double t0, double t1, double max_step)
    : t0_(t0), t1_(t1) {
  if (!(t1 > t0))
    throw InputError("OrbitSampler: empty time range [" + std::to_string(t0) + ", " + std::to_string(t1) +
                     "] s");
  if (!(max_step > 0.0))
    throw InputError("OrbitSampler: node spacing " + std::to_string(max_step) + " s, allowed > 0");
  orbits.require_range(t0, t1);
  const auto intervals = std::max<std::size_t>(3, static_cast<std::size_t>(std::ceil((t1 - t0) / max_step)));
  h_ = (t1 - t0) / static_cast<double>(intervals);
  nodes_.resize((intervals + 1) * n_values);
  for (std::size_t j = 0; j <= intervals; ++j) {
    const double t = j == intervals ? t1 : t0 + static_cast<double>(j) * h_;
    const dynamics::OrbitInput q = exact(orbits, sc, t);
    double* v = nodes_.data() + j * n_values;
    v[0] = q.breathing_angle;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v[1 + 3 * r + c] = q.T_OJ(r, c);
    for (int c = 0; c < 3; ++c) {
      v[10 + c] = q.omega_OJ(c);
      v[13 + c] = q.omega_dot_OJ(c);
    }
  }
}

dynamics::OrbitInput OrbitSampler::at(double t) const {
  if (!(t >= t0_ && t <= t1_))
    throw InputError("OrbitSampler: t = " + std::to_string(t) + " s outside the sampled range [" +
                     std::to_string(t0_) + ", " + std::to_string(t1_) + "] s");
  const std::size_t last = nodes() - 1;
  const double u = (t - t0_) / h_;
  const auto j = std::min(static_cast<std::size_t>(u), last - 1);
  // Stencil nodes s … s+3 around the interval [j, j+1].
  const std::size_t s = std::min(j == 0 ? 0 : j - 1, last - 3);
  const double x = u - static_cast<double>(s);  // position in node units relative to node s
  const double w[4] = {-(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0, x * (x - 2.0) * (x - 3.0) / 2.0,
                       -x * (x - 1.0) * (x - 3.0) / 2.0, x * (x - 1.0) * (x - 2.0) / 6.0};
  double v[n_values] = {};
  for (std::size_t k = 0; k < 4; ++k) {
    const double* n = nodes_.data() + (s + k) * n_values;
    for (std::size_t c = 0; c < n_values; ++c) v[c] += w[k] * n[c];
  }
  dynamics::OrbitInput in;
  in.breathing_angle = v[0];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) in.T_OJ(r, c) = v[1 + 3 * r + c];
  in.omega_OJ = dynamics::Vec3(v[10], v[11], v[12]);
  in.omega_dot_OJ = dynamics::Vec3(v[13], v[14], v[15]);
  return in;
}

}  // namespace ttlsim::closedloop
