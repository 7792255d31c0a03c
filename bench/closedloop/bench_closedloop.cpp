// Closed-loop costs: one spacecraft's step (sensing, four DFACS loops, RKF45 plant) without noise
// generation, and the one-day benchmark: the constellation of three spacecraft for one day at
// 16 Hz with every App. A noise, the orbit sampling and the ADC of all 114 channels (SimProducts),
// with the peak resident memory of the process (target ≤ 6 s on one core, ≤ 1 GiB).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "closedloop/constellation.hpp"
#include "core/parameters.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "orbits/keplerian_orbits.hpp"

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

// The 57 channels pipeline::make_views reads (the analysis inputs of a task without stored series).
static std::vector<std::string> analysis_channels() {
  std::vector<std::string> c;
  for (Mosa m : all_mosas) {
    const std::string id(name(m));
    for (const char* p : {"dws_eta_rate/", "dws_phi_rate/", "mosa_eta_rate/", "mosa_phi_rate/"})
      c.push_back(p + id);
    c.push_back("states/mosa" + id + "/eta_rate");
    c.push_back("states/mosa" + id + "/phi_rate");
  }
  for (int i = 1; i <= 3; ++i)
    for (const char* a : {"theta_rate", "eta_rate", "phi_rate"})
      c.push_back("states/sc" + std::to_string(i) + "/" + a);
  return c;
}

// Duration in seconds as the first benchmark argument (86400: the one-day benchmark); the
// second selects the SimProducts channels: 0 all 114, 1 the 57 the analysis reads.
static void BM_ConstellationDay(benchmark::State& state) {
  const char* file = TTLSIM_SOURCE_DIR "/params/lisa.toml";
  closedloop::ConstellationConfig c;
  c.params = load_parameters(file);
  c.dfacs = control::load_dfacs(file);
  c.key = NoiseKey{1, 2};
  c.adc_taps = instrument::default_adc_taps(16.0);
  if (state.range(1) == 1) c.channels = analysis_channels();
  const orbits::KeplerianOrbits o;
  const auto n = static_cast<std::size_t>(state.range(0) * 16);
  std::size_t outputs = 0;
  for (auto _ : state) {
    const closedloop::SimProducts p =
        closedloop::simulate_constellation(o, TimeGrid::from_rate(0.0, 16.0, n), c);
    outputs = p.grid.size;
    benchmark::DoNotOptimize(p.series.front().data.data());
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["peak_rss_MiB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  state.counters["outputs"] = static_cast<double>(outputs);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n * 3));  // spacecraft steps
}
BENCHMARK(BM_ConstellationDay)
    ->Args({3600, 0})
    ->Args({86400, 0})
    ->Args({3600, 1})
    ->Args({86400, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
