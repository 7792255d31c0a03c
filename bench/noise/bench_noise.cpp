// Throughput of noise generation for one day at 16 Hz (1 382 400 samples), generated in streaming
// blocks of 16 384 samples (what a closed-loop or instrument stage would ask for).
#include <benchmark/benchmark.h>

#include <vector>

#include "core/noise_stream.hpp"
#include "core/shaped_noise.hpp"

using namespace ttlsim;

namespace {

constexpr std::size_t day_16hz = 86400 * 16;
constexpr std::size_t block = 16384;

void run_shaped(benchmark::State& state, const PsdShape& shape) {
  std::vector<double> buf(block);
  std::uint64_t task = 0;
  for (auto _ : state) {
    ShapedNoise noise(NoiseStream({1, task++}, "bench"), shape, 16.0);
    for (std::size_t done = 0; done < day_16hz; done += block) {
      const std::size_t len = std::min(block, day_16hz - done);
      noise.generate(std::span(buf).first(len));
      benchmark::DoNotOptimize(buf.data());
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * day_16hz));
}

void BM_Uniform(benchmark::State& state) {
  std::uint64_t task = 0;
  for (auto _ : state) {
    NoiseStream s({1, task++}, "bench");
    double acc = 0.0;
    for (std::size_t i = 0; i < day_16hz; ++i) acc += s.uniform();
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * day_16hz));
}

void BM_GaussianBulk(benchmark::State& state) {
  std::vector<double> buf(block);
  std::uint64_t task = 0;
  for (auto _ : state) {
    NoiseStream s({1, task++}, "bench");
    for (std::size_t done = 0; done < day_16hz; done += block) {
      s.gaussian(std::span(buf).first(std::min(block, day_16hz - done)));
      benchmark::DoNotOptimize(buf.data());
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * day_16hz));
}

void BM_GaussianScalar(benchmark::State& state) {
  std::uint64_t task = 0;
  for (auto _ : state) {
    NoiseStream s({1, task++}, "bench");
    double acc = 0.0;
    for (std::size_t i = 0; i < day_16hz; ++i) acc += s.gaussian();
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * day_16hz));
}

void BM_White(benchmark::State& state) { run_shaped(state, PsdShape::white(1.0)); }
void BM_Laser(benchmark::State& state) { run_shaped(state, PsdShape::laser(30.0)); }
void BM_Oms(benchmark::State& state) { run_shaped(state, PsdShape::oms_frequency(6.35e-12)); }
void BM_TestMass(benchmark::State& state) { run_shaped(state, PsdShape::test_mass_velocity(2.4e-15)); }

}  // namespace

BENCHMARK(BM_Uniform)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussianScalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussianBulk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_White)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Laser)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Oms)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TestMass)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
