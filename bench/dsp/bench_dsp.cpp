// Throughput of the dsp building blocks on one day of data: sosfiltfilt (App. B band-pass) and
// Welch at 4 Hz (345 600 samples), the ADC decimator on one day at 16 Hz (1 382 400 samples).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <span>
#include <vector>

#include "dsp/butterworth.hpp"
#include "dsp/decimator.hpp"
#include "dsp/fir_design.hpp"
#include "dsp/sos_filter.hpp"
#include "dsp/welch.hpp"

namespace {

constexpr std::size_t kDay4Hz = 86400 * 4;
constexpr std::size_t kDay16Hz = 86400 * 16;

std::vector<double> data(std::size_t n) {
  std::vector<double> x(n);
  std::uint64_t s = 1;
  for (double& v : x) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    v = static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
  }
  return x;
}

void BM_Sosfiltfilt_Bandpass5_Day4Hz(benchmark::State& state) {
  const auto x = data(kDay4Hz);
  const auto sos = ttlsim::dsp::butterworth(5, ttlsim::dsp::BandType::bandpass, {15e-3, 70e-3}, 4.0);
  for (auto _ : state) benchmark::DoNotOptimize(ttlsim::dsp::sosfiltfilt(sos, x));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kDay4Hz));
}
BENCHMARK(BM_Sosfiltfilt_Bandpass5_Day4Hz)->Unit(benchmark::kMillisecond);

// The multi-series call (four series in vector lanes, bit-identical per series): range(0) series
// of one day, time per series is the figure to compare with the single-series call above.
void BM_SosfiltfiltLanes_Bandpass5_Day4Hz(benchmark::State& state) {
  const auto k = static_cast<std::size_t>(state.range(0));
  const auto x = data(kDay4Hz);
  std::vector<std::vector<double>> y(k, std::vector<double>(kDay4Hz));
  const std::vector<std::span<const double>> in(k, x);
  const std::vector<std::span<double>> out(y.begin(), y.end());
  const auto sos = ttlsim::dsp::butterworth(5, ttlsim::dsp::BandType::bandpass, {15e-3, 70e-3}, 4.0);
  for (auto _ : state) {
    ttlsim::dsp::sosfiltfilt(sos, in, 0, out);
    benchmark::DoNotOptimize(y.front().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(k * kDay4Hz));
}
BENCHMARK(BM_SosfiltfiltLanes_Bandpass5_Day4Hz)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

// Welch with the LISA defaults (Nuttall4, 70.5 % overlap); range(0) = N_avg.
void BM_Welch_Nuttall4_Day4Hz(benchmark::State& state) {
  const auto x = data(kDay4Hz);
  ttlsim::dsp::WelchOptions o;
  o.navg = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ttlsim::dsp::welch(x, 4.0, o));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kDay4Hz));
}
BENCHMARK(BM_Welch_Nuttall4_Day4Hz)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// The default ADC (Kaiser 240 dB, 145 taps), 16 Hz -> 4 Hz, fed in blocks of range(0) samples.
void BM_AdcDecimator_Day16Hz(benchmark::State& state) {
  const auto x = data(kDay16Hz);
  const auto taps = ttlsim::dsp::kaiser_lowpass(240.0, 1.1, 2.9, 16.0);
  const auto block = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    ttlsim::dsp::DecimatingFir dec(taps, 4);
    for (std::size_t pos = 0; pos < x.size(); pos += block) {
      const std::size_t m = std::min(block, x.size() - pos);
      benchmark::DoNotOptimize(dec.push(std::span<const double>(x).subspan(pos, m)));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kDay16Hz));
}
BENCHMARK(BM_AdcDecimator_Day16Hz)->Arg(1024)->Arg(kDay16Hz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
