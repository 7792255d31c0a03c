// τ_ij and τ̇_ij of the six links on one day at 16 Hz (1 382 400 samples × 6 links), per orbit kind.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/constants.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "orbits/oem_orbits.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;

namespace {
const TimeGrid day_at_16hz = TimeGrid::from_rate(1000.0, constants::fs_physics, 86400 * 16);

void run(benchmark::State& st, const Orbits& o) {
  for (auto _ : st) {
    LinkSeries s = o.link_series(day_at_16hz);
    benchmark::DoNotOptimize(s.ltt[Mosa::m12].data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(day_at_16hz.size) * 6);
}

void BM_Keplerian(benchmark::State& st) { run(st, KeplerianOrbits()); }
void BM_KeplerianShapiro(benchmark::State& st) {
  KeplerianParameters p;
  p.shapiro = true;
  run(st, KeplerianOrbits(p));
}
void BM_LisaOrbitsFile(benchmark::State& st) {
  const auto path = std::filesystem::temp_directory_path() / "ttlsim_bench_orbits.h5";
  write_lisa_orbits_file(KeplerianOrbits(), path.string(), TimeGrid{0.0, 1e4, 20});
  const LisaOrbitsFile f(path.string());
  run(st, f);
  std::filesystem::remove(path);
}
void BM_Oem(benchmark::State& st) {
  const std::string dir = std::string(TTLSIM_SHARED_DIR) + "/data/orbits/esa-crema-2p0-trailing/";
  const std::string stem = dir + "trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa";
  if (!std::filesystem::exists(stem + "1.oem")) {
    st.SkipWithError("shipped OEM files not found (data/orbits)");
    return;
  }
  run(st, OemOrbits::from_files({stem + "1.oem", stem + "2.oem", stem + "3.oem"}));
}
void BM_BreathingAnglesKeplerian(benchmark::State& st) {
  const KeplerianOrbits o;
  for (auto _ : st) {
    auto phi = o.breathing_angles(day_at_16hz);
    benchmark::DoNotOptimize(phi.sc(1).data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(day_at_16hz.size) * 3);
}
}  // namespace

BENCHMARK(BM_Keplerian)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_KeplerianShapiro)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_LisaOrbitsFile)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Oem)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_BreathingAnglesKeplerian)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
