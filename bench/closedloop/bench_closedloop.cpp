// One spacecraft's closed-loop step (sensing, four DFACS loops, RKF45 plant) without noise
// generation; three spacecraft × 1.3824e6 steps make one simulated day.
#include <benchmark/benchmark.h>

#include "closedloop/spacecraft_loop.hpp"
#include "core/parameters.hpp"

using namespace ttlsim;

static void BM_SpacecraftLoopStep(benchmark::State& state) {
  const char* file = TTLSIM_SOURCE_DIR "/params/lisa.toml";
  closedloop::SpacecraftLoop loop(load_parameters(file).plant, control::load_dfacs(file));
  dynamics::PlantState x = dynamics::PlantState::Zero();
  dynamics::sc_alpha(x).setConstant(1e-9);
  loop.reset(x);
  closedloop::StepNoise w;
  w.dws.mosa[0].eta = 1e-10;
  w.torque(0) = 1e-8;
  const dynamics::OrbitInput orbit;
  for (auto _ : state) {
    loop.step(orbit, w);
    benchmark::DoNotOptimize(loop.state().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SpacecraftLoopStep);

BENCHMARK_MAIN();
