// Instrument beatnotes (ISI/RFI/TMI of six MOSAs, all App. A noises, Doppler propagation, ADC) on
// Keplerian orbits, and the same with orbits whose light travel times are cheap (static), to
// separate the cost of the light-time iteration.
#include <benchmark/benchmark.h>

#include "instrument/beatnote_simulator.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "orbits/static_orbits.hpp"

using namespace ttlsim;

namespace {
instrument::InstrumentConfig config() {
  instrument::InstrumentConfig c;
  c.levels = InstrumentNoise{30.0, 6.35e-12, 1.42e-12, 3.32e-12, 3e-12, 2.4e-15};
  return c;
}

template <class O>
void run(benchmark::State& state) {
  const O orbits;
  const auto seconds = static_cast<double>(state.range(0));
  const TimeGrid grid{0.0, 1.0 / 16.0, static_cast<std::size_t>(seconds * 16)};
  for (auto _ : state) {
    auto out = instrument::simulate_instrument(orbits, grid, NoiseKey{1, 2}, config());
    benchmark::DoNotOptimize(out.beatnotes.isi[Mosa::m12].data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.size) * 6);
}
}  // namespace

BENCHMARK(run<orbits::KeplerianOrbits>)->Name("instrument/keplerian")->Arg(86400)->Unit(benchmark::kSecond);
BENCHMARK(run<orbits::StaticOrbits>)->Name("instrument/static")->Arg(86400)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
