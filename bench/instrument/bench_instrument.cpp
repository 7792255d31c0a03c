// Instrument beatnotes (ISI/RFI/TMI of six MOSAs, all App. A noises, Doppler propagation, ADC) on
// Keplerian orbits, on the ESA trailing OEM orbits of the nominal task, and on orbits whose light
// travel times are cheap (static), to separate the cost of the light-time iteration. One day, and
// half an hour for profiling (callgrind).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "instrument/beatnote_simulator.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "orbits/oem_orbits.hpp"
#include "orbits/static_orbits.hpp"

using namespace ttlsim;

namespace {
instrument::InstrumentConfig config() {
  instrument::InstrumentConfig c;
  c.levels = InstrumentNoise{30.0, 6.35e-12, 1.42e-12, 3.32e-12, 3e-12, 2.4e-15};
  return c;
}

void run(benchmark::State& state, const orbits::Orbits& orbits) {
  const auto seconds = static_cast<double>(state.range(0));
  const TimeGrid grid{0.0, 1.0 / 16.0, static_cast<std::size_t>(seconds * 16)};
  for (auto _ : state) {
    auto out = instrument::simulate_instrument(orbits, grid, NoiseKey{1, 2}, config());
    benchmark::DoNotOptimize(out.beatnotes.isi[Mosa::m12].data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.size) * 6);
}

void keplerian(benchmark::State& state) { run(state, orbits::KeplerianOrbits()); }
void static_orbits(benchmark::State& state) { run(state, orbits::StaticOrbits()); }
void oem(benchmark::State& state) {
  const std::string stem =
      std::string(TTLSIM_SHARED_DIR) +
      "/data/orbits/esa-crema-2p0-trailing/trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa";
  if (!std::filesystem::exists(stem + "1.oem")) {
    state.SkipWithError("shipped OEM files not found (data/orbits)");
    return;
  }
  run(state, orbits::OemOrbits::from_files({stem + "1.oem", stem + "2.oem", stem + "3.oem"}));
}
}  // namespace

BENCHMARK(keplerian)->Name("instrument/keplerian")->Arg(86400)->Arg(1800)->Unit(benchmark::kSecond);
BENCHMARK(oem)->Name("instrument/oem")->Arg(86400)->Arg(1800)->Unit(benchmark::kSecond);
BENCHMARK(static_orbits)->Name("instrument/static")->Arg(86400)->Arg(1800)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
