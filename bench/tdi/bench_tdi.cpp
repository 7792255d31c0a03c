// TDI on one day at 4 Hz (345 600 samples): X, Y, Z of the full readout plus 24 single-link
// regressors (target: ≤ 1.5 s on one core), and its parts.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "tdi/michelson.hpp"

namespace {

using namespace ttlsim;
using namespace ttlsim::tdi;

constexpr std::size_t n = 345600;
constexpr double fs = 4.0;

Delays day_delays() {
  const double t0[] = {8.301, 8.45, 8.1917, 8.3023, 8.4488, 8.1931};
  const double r0[] = {1.2e-8, -0.8e-8, 2.0e-8, 1.1e-8, -0.9e-8, 1.9e-8};
  Delays d;
  d.fs = fs;
  for (std::size_t m = 0; m < n_mosa; ++m) {
    d.tau[m].resize(n);
    d.tau_dot[m].assign(n, r0[m]);
    for (std::size_t k = 0; k < n; ++k) d.tau[m][k] = t0[m] + r0[m] * static_cast<double>(k) / fs;
  }
  return d;
}

std::vector<double> noise(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(n);
  for (auto& v : x) v = u(g);
  return x;
}

struct Data {
  Delays delays = day_delays();
  PerMosa<std::vector<double>> eta;
  std::vector<std::vector<double>> regressor;  // 24 series, 4 per link
  std::vector<LinkInputs> sets;                // full readout + 24 single-link inputs
  Data() {
    std::mt19937_64 g(1);
    LinkInputs full;
    for (Mosa m : all_mosas) {
      eta[m] = noise(g);
      full.link[m] = eta[m];
    }
    sets.push_back(full);
    for (std::size_t r = 0; r < 24; ++r) regressor.push_back(noise(g));
    for (std::size_t r = 0; r < 24; ++r) {
      LinkInputs in;
      in.link[r % n_mosa] = regressor[r];
      sets.push_back(in);
    }
  }
};

const Data& data() {
  static const Data d;
  return d;
}

// Preparation (chain shifts, Doppler factors, stencils) plus evaluation on all 25 input sets.
void BM_XYZ_Full_Plus_24_Regressors(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    const MichelsonTdi tdi(d.delays);
    auto out = tdi.evaluate(d.sets);
    benchmark::DoNotOptimize(out.front().x.data());
  }
}
BENCHMARK(BM_XYZ_Full_Plus_24_Regressors)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Prepare_XYZ(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    const MichelsonTdi tdi(d.delays);
    benchmark::DoNotOptimize(&tdi);
  }
}
BENCHMARK(BM_Prepare_XYZ)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Evaluate_XYZ_Full_Readout(benchmark::State& state) {
  const Data& d = data();
  const MichelsonTdi tdi(d.delays);
  for (auto _ : state) {
    auto out = tdi(d.sets.front());
    benchmark::DoNotOptimize(out.x.data());
  }
}
BENCHMARK(BM_Evaluate_XYZ_Full_Readout)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Evaluate_XYZ_24_Regressors(benchmark::State& state) {
  const Data& d = data();
  const MichelsonTdi tdi(d.delays);
  const std::span<const LinkInputs> regs(d.sets.data() + 1, 24);
  for (auto _ : state) {
    auto out = tdi.evaluate(regs);
    benchmark::DoNotOptimize(out.front().x.data());
  }
}
BENCHMARK(BM_Evaluate_XYZ_24_Regressors)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Intermediate_Variables_Eta(benchmark::State& state) {
  const Data& d = data();
  Beatnotes b;
  for (Mosa m : all_mosas) b.isi[m] = b.rfi[m] = b.tmi[m] = d.eta[m];
  for (auto _ : state) {
    auto eta = intermediate_variables(b, d.delays);
    benchmark::DoNotOptimize(eta.link[Mosa::m12].data());
  }
}
BENCHMARK(BM_Intermediate_Variables_Eta)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
