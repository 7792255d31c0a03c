// Through the whole instrument path (TTL injected in the BeatnoteSimulator's slots at
// 16 Hz, ADC, ξ/η, second-generation TDI, band-pass, LS) with a noise-free readout and
// well-conditioned synthetic angle rates, Ĉ = +C to ≤ 1e-6 relative; the fit is unchanged in the
// A, E, T basis (the paper's invariance).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "inference/assembly.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "orbits/keplerian_orbits.hpp"

namespace ttlsim::pipeline {
namespace {

// Twelve rate channels, each a sum of three in-band sinusoids at distinct incommensurate
// frequencies: linearly independent regressors (well-conditioned).
double rate(std::size_t channel, double t) {
  double r = 0;
  for (int j = 0; j < 3; ++j) {
    const double f = 0.017 + 0.0013 * static_cast<double>(channel) + 0.0171 * j + 0.00037 * j * j;
    r += 1e-9 * std::sin(2 * M_PI * f * t + 0.7 * static_cast<double>(channel) + 1.3 * j);
  }
  return r;
}

struct InstrumentRun {
  instrument::InstrumentOutput out;
  inference::AngleRates rates;  // at the output rate, aligned with the ADC outputs
};

InstrumentRun run_instrument(const inference::Coefficients& c) {
  const orbits::KeplerianOrbits orbits;
  const TimeGrid grid{0.0, 1.0 / constants::fs_physics,
                      static_cast<std::size_t>(9000 * constants::fs_physics)};
  instrument::InstrumentConfig cfg;
  cfg.noises = {false, false, false, false, false, false};
  instrument::BeatnoteSimulator sim(orbits, grid, NoiseKey{1, 2}, cfg);
  const std::size_t block = 4096;
  PerMosa<std::vector<double>> rx, tx;
  for (Mosa m : all_mosas) rx[m].resize(block), tx[m].resize(block);
  using inference::Angle;
  using inference::coeff_index;
  using inference::Side;
  for (std::size_t first = 0; first < grid.size; first += block) {
    const std::size_t n = std::min(block, grid.size - first);
    instrument::SlotBlock slots;
    for (Mosa m : all_mosas) {
      for (std::size_t k = 0; k < n; ++k) {
        const double t = grid.time(first + k);
        const double eta = rate(index(m), t), phi = rate(6 + index(m), t);
        rx[m][k] =
            c[coeff_index(Side::rx, Angle::eta, m)] * eta + c[coeff_index(Side::rx, Angle::phi, m)] * phi;
        tx[m][k] =
            c[coeff_index(Side::tx, Angle::eta, m)] * eta + c[coeff_index(Side::tx, Angle::phi, m)] * phi;
      }
      slots.ttl_rx[m] = std::span<const double>(rx[m].data(), n);
      slots.ttl_tx[m] = std::span<const double>(tx[m].data(), n);
    }
    sim.push(n, slots);
  }
  InstrumentRun r{sim.finish(), {}};
  // Output k holds the (linear-phase) ADC output: the input at grid time − adc_delay.
  for (Mosa m : all_mosas) {
    r.rates.eta[m].resize(r.out.grid.size);
    r.rates.phi[m].resize(r.out.grid.size);
    for (std::size_t k = 0; k < r.out.grid.size; ++k) {
      const double t = r.out.grid.time(k) - r.out.adc_delay;
      r.rates.eta[m][k] = rate(index(m), t);
      r.rates.phi[m][k] = rate(6 + index(m), t);
    }
  }
  return r;
}

inference::Coefficients fit(const InstrumentRun& r, inference::Basis basis) {
  const tdi::LinkSeries eta = tdi::intermediate_variables(r.out.beatnotes, r.out.delays);
  inference::FitInputs in;
  in.dws = r.rates;
  in.delays = &r.out.delays;
  in.readout = tdi::inputs_of(eta);
  in.t_start = r.out.grid.t0;
  in.basis = basis;
  in.residual = false;
  const inference::FitProblem p = inference::assemble(in);
  EXPECT_LT(p.model.condition(), 100.0);
  return p.model.solve(p.readout.at(inference::Coefficients{}));
}

TEST(InstrumentPath, NoiseFreeReadoutRecoversPlusC) {
  const inference::Coefficients c = inference::random_coefficients(23e-3, NoiseKey{3, 4}, "instrument-path");
  const InstrumentRun r = run_instrument(c);
  const inference::Coefficients xyz = fit(r, inference::Basis::xyz);
  const inference::Coefficients aet = fit(r, inference::Basis::aet);
  double err = 0, inv = 0, scale = 0;
  for (std::size_t k = 0; k < inference::n_coeff; ++k) {
    err = std::max(err, std::abs(xyz[k] - c[k]));
    inv = std::max(inv, std::abs(aet[k] - xyz[k]));
    scale = std::max(scale, std::abs(c[k]));
  }
  std::cout << "instrument path: max |Ĉ − C|/max|C| = " << err / scale << ", AET vs XYZ " << inv / scale
            << "\n";
  EXPECT_LE(err / scale, 1e-6);
  EXPECT_LE(inv / scale, 1e-9);
}

}  // namespace
}  // namespace ttlsim::pipeline
