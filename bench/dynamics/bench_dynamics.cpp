// Open-loop plant of three spacecraft at 16 Hz: the fast RKF45 path and the ARKODE
// reference. Inputs are held sinusoids (not state-dependent: no controller cost is included); the
// cost of a step does not depend on the values. BM_*_Day runs one day; ARKODE is timed on 1e4 s and
// its day figure is that time × 8.64 (reported as the "day_s" counter).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "core/parameters.hpp"
#include "dynamics/spacecraft_plant.hpp"

namespace {

using namespace ttlsim::dynamics;

ttlsim::PlantParameters bench_parameters() {
  ttlsim::PlantParameters p = ttlsim::load_parameters(ttlsim::default_parameter_path()).plant;
  p.test_mass.stiffness = 1e-6;  // keep the open-loop test masses bounded over a day
  return p;
}

OrbitInput orbit(double t) {
  const double rate = 2.0 * M_PI / 3.15581e7;
  OrbitInput o;
  o.omega_OJ = Vec3(0.0, 0.0, rate);
  o.T_OJ = rot_z(rate * t);
  o.breathing_angle = M_PI / 3.0 + 0.01 * std::sin(2.0 * M_PI * t / 86400.0);
  return o;
}

ActuationInput input(double t) {
  ActuationInput u;
  const Vec3 s(std::sin(0.27 * t), std::cos(0.13 * t), std::sin(0.05 * t));
  u.thrust_torque = 1e-8 * s;
  u.thrust_force = 1e-7 * s;
  u.mosa_torque = {1e-14 * s, -1e-14 * s};
  u.tm_force = {1e-14 * s, 1e-14 * s};
  return u;
}

// Advances three plants by `steps` steps; returns the wall time per spacecraft-step via counters.
void run(benchmark::State& state, Integrator integrator, long steps) {
  const auto p = bench_parameters();
  for (auto _ : state) {
    std::array<SpacecraftPlant, 3> plants{SpacecraftPlant(p, {}, integrator),
                                          SpacecraftPlant(p, {}, integrator),
                                          SpacecraftPlant(p, {}, integrator)};
    for (long k = 0; k < steps; ++k) {
      const double t = plants[0].time();
      const ActuationInput u = input(t);
      const OrbitInput o = orbit(t);
      for (auto& plant : plants) plant.step(u, o);
    }
    benchmark::DoNotOptimize(plants[2].state().data());
  }
  const double sc_steps = 3.0 * static_cast<double>(steps) * static_cast<double>(state.iterations());
  state.counters["us_per_sc_step"] =
      benchmark::Counter(sc_steps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // Seconds of wall time per simulated day of the three spacecraft.
  state.counters["day_s"] =
      benchmark::Counter(static_cast<double>(steps) / (86400.0 * 16.0),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FastPath_Day(benchmark::State& state) { run(state, Integrator::rkf45, 16L * 86400L); }
void BM_Arkode_1e4s(benchmark::State& state) { run(state, Integrator::arkode, 16L * 10000L); }
void BM_FastPath_1e4s(benchmark::State& state) { run(state, Integrator::rkf45, 16L * 10000L); }

BENCHMARK(BM_FastPath_Day)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FastPath_1e4s)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Arkode_1e4s)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
