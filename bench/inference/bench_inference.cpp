// One day at 4 Hz (345 600 samples): assembling the 24 regressors and the readout through TDI,
// filtering and stacking them, AᵀA, the QR factorisation, projecting S0 and A_true, and the
// analysis of one extra coefficient set on an existing simulation (LS + heuristic Tikhonov, RMS,
// predicted bias, subtraction residual).
#include <benchmark/benchmark.h>

#include <memory>

#include "inference/assembly.hpp"
#include "inference/bias.hpp"
#include "inference/diagnostics.hpp"
#include "inference/estimators.hpp"
#include "inference/filtering.hpp"
#include "inference/regressors.hpp"
#include "inference/synthetic.hpp"  // tests/inference: the synthetic inputs of the tests

namespace ttlsim::inference {
namespace {

constexpr std::size_t n_day = 86400 * 4;

struct Day {
  tdi::Delays d = test::kepler_like_delays(n_day);
  AngleRates rates = test::random_rates(n_day, 1e-9);
  tdi::MichelsonTdi tdi{d};
  RegressorInputs in{rates, d};
  tdi::LinkSeries readout = ttl_readout(in, equal_coefficients(23e-3));
  std::vector<tdi::Michelson> cols;
  Segment seg;
  Filter bp = band_pass(FilterSpec{}, test::fs);
  Eigen::MatrixXd a;
  Eigen::VectorXd s;
};

Day& day() {
  static std::unique_ptr<Day> d = [] {
    auto p = std::make_unique<Day>();
    const tdi::LinkInputs extra = tdi::inputs_of(p->readout);
    p->cols = tdi_columns(p->tdi, p->in, {&extra, 1});
    p->seg = plan_segment(FilterSpec{}, n_day, test::fs, 0.0, common_valid(p->cols));
    p->a = stack_columns(std::span<const tdi::Michelson>(p->cols.data(), n_coeff), p->bp, p->seg);
    p->s = stack(p->cols.back(), p->bp, p->seg);
    return p;
  }();
  return *d;
}

void BM_RegressorInputs(benchmark::State& st) {
  Day& d = day();
  for (auto _ : st) benchmark::DoNotOptimize(RegressorInputs(d.rates, d.d));
}
BENCHMARK(BM_RegressorInputs)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_TdiOf24ColumnsAndReadout(benchmark::State& st) {
  Day& d = day();
  const tdi::LinkInputs extra = tdi::inputs_of(d.readout);
  for (auto _ : st) benchmark::DoNotOptimize(tdi_columns(d.tdi, d.in, {&extra, 1}));
}
BENCHMARK(BM_TdiOf24ColumnsAndReadout)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_FilterAndStack25(benchmark::State& st) {
  Day& d = day();
  for (auto _ : st) {
    benchmark::DoNotOptimize(
        stack_columns(std::span<const tdi::Michelson>(d.cols.data(), n_coeff), d.bp, d.seg));
    benchmark::DoNotOptimize(stack(d.cols.back(), d.bp, d.seg));
  }
}
BENCHMARK(BM_FilterAndStack25)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Gram(benchmark::State& st) {
  Day& d = day();
  for (auto _ : st) benchmark::DoNotOptimize(gram_of(d.a));
}
BENCHMARK(BM_Gram)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LinearModelQr(benchmark::State& st) {
  Day& d = day();
  for (auto _ : st) benchmark::DoNotOptimize(LinearModel(d.a));
}
BENCHMARK(BM_LinearModelQr)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ProjectS0AndATrue(benchmark::State& st) {
  Day& d = day();
  const LinearModel m(d.a);
  for (auto _ : st) benchmark::DoNotOptimize(ReadoutModel(m, d.s, d.a));
}
BENCHMARK(BM_ProjectS0AndATrue)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_SubtractionResidualSetup(benchmark::State& st) {
  Day& d = day();
  const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, test::fs, true);
  for (auto _ : st)
    benchmark::DoNotOptimize(
        SubtractionResidual(std::span<const tdi::Michelson>(d.cols.data(), n_coeff), lp, d.seg));
}
BENCHMARK(BM_SubtractionResidualSetup)->Unit(benchmark::kMillisecond)->Iterations(1);

// assemble(): DWS and true-rate regressors and the readout through one TDI call, filtering,
// QR, projections and the residual setup — the whole fixed inference cost of one simulation.
void BM_AssembleOneDay(benchmark::State& st) {
  Day& d = day();
  FitInputs in;
  in.dws = d.rates;
  in.truth = d.rates;
  in.delays = &d.d;
  in.readout = tdi::inputs_of(d.readout);
  for (auto _ : st) benchmark::DoNotOptimize(assemble(in));
}
BENCHMARK(BM_AssembleOneDay)->Unit(benchmark::kMillisecond)->Iterations(1);

// Everything one more coefficient set costs once the simulation is analysed.
void BM_ExtraCoefficientSet(benchmark::State& st) {
  Day& d = day();
  const LinearModel m(d.a);
  const ReadoutModel rm(m, d.s, d.a);
  const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, test::fs, true);
  const SubtractionResidual res(std::span<const tdi::Michelson>(d.cols.data(), n_coeff), lp, d.seg);
  BiasK k;
  k.eta = {-0.0431, -0.0229, 0.0378, 0.0369};
  k.phi = {-0.25, -0.0037, 0.0122, 0.0108};
  int v = 0;
  for (auto _ : st) {
    const Coefficients c = random_coefficients(23e-3, NoiseKey{1, 2}, std::to_string(v++));
    const Projected p = rm.at(c);
    const Coefficients ls = m.solve(p), tk = m.solve(p, heuristic_lambda(0.2e-9));
    benchmark::DoNotOptimize(rms_error(ls, c, 23e-3));
    benchmark::DoNotOptimize(rms_error(tk, c, 23e-3));
    benchmark::DoNotOptimize(predicted_bias(k, c));
    benchmark::DoNotOptimize(res(ls, c));
    benchmark::DoNotOptimize(res(tk, c));
  }
}
BENCHMARK(BM_ExtraCoefficientSet)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ttlsim::inference

BENCHMARK_MAIN();
