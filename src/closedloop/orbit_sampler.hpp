#pragma once
// The orbital quantities one spacecraft's EOM and sensing need (paper Methods: Dynamics, Methods:
// Sensing): breathing angle φ_b,i, T_O/J, ω_O/J^J and ω̇_O/J^J. They vary over months (orbital
// period one year, breathing ±1° over it), so they are evaluated on a coarse uniform grid of nodes
// and interpolated per physics step with the 4-point (cubic) Lagrange polynomial of the nearest
// nodes; at the ends the stencil is shifted inside. Error of one component q over node spacing h:
// ≤ (3/128)·h⁴·max|q⁗| (measured in tests/closedloop/test_orbit_sampler.cpp, documented in
// docs/physics-model/closedloop.md).
#include <vector>

#include "dynamics/spacecraft_dynamics.hpp"
#include "orbits/orbits.hpp"

namespace ttlsim::closedloop {

class OrbitSampler {
 public:
  // Nodes cover [t0, t1] (at least 4, spacing ≤ max_step); the orbits must cover [t0, t1].
  OrbitSampler(const orbits::Orbits& orbits, int sc, double t0, double t1, double max_step = 600.0);

  // Interpolated orbital input at t ∈ [t0, t1] (InputError outside).
  dynamics::OrbitInput at(double t) const;
  // The same quantities evaluated directly from the orbits (the reference of the interpolation).
  static dynamics::OrbitInput exact(const orbits::Orbits& orbits, int sc, double t);

  double step() const { return h_; }
  std::size_t nodes() const { return nodes_.size() / n_values; }

 private:
  static constexpr std::size_t n_values = 16;  // φ_b, T_OJ (9, row-major), ω (3), ω̇ (3)
  double t0_, t1_, h_;
  std::vector<double> nodes_;  // n_values per node
};

}  // namespace ttlsim::closedloop
