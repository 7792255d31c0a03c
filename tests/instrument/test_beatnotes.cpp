// Beatnote model checks that do not need TDI: the TTL sign convention, propagation of the
// transmitted beam with its delay and the ADC, block-size invariance and seed determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "orbits/static_orbits.hpp"

using namespace ttlsim;
using namespace ttlsim::instrument;

namespace {
InstrumentConfig quiet() {
  InstrumentConfig c;
  c.noises = NoiseSwitches{false, false, false, false, false, false};
  return c;
}
InstrumentConfig all_noises() {
  InstrumentConfig c;
  c.levels = InstrumentNoise{30.0, 6.35e-12, 1.42e-12, 3.32e-12, 3e-12, 2.4e-15};
  return c;
}
constexpr double two_pi = 2.0 * constants::pi;
}  // namespace

// S_TTL = −(ν0/c)·C·α̇ (paper Methods: TTL): a receive-side TTL path-length rate u(t) appears in
// ISI_ij as −(ν0/c)·u, a transmit-side one of MOSA ji as −(ν0/c)·(1 − τ̇)·u(t − τ_ij), both after
// the ADC (group delay d, passband gain 1 at 10 mHz).
TEST(Beatnotes, TtlSignAndDelayThroughTheAdc) {
  const orbits::StaticOrbits orbits;
  const TimeGrid grid{0.0, 1.0 / 16.0, 16 * 600};
  const double f = 0.01, amp = 1e-9;  // [Hz], [m/s]
  std::vector<double> u(grid.size), zero;
  for (std::size_t k = 0; k < grid.size; ++k) u[k] = amp * std::sin(two_pi * f * grid.time(k));

  BeatnoteSimulator sim(orbits, grid, NoiseKey{1, 2}, quiet());
  SlotBlock slots;
  slots.ttl_rx[Mosa::m12] = u;  // MOSA 12 receiving
  slots.ttl_tx[Mosa::m31] = u;  // MOSA 31 transmitting: acts in link 13
  sim.push(grid.size, slots);
  const InstrumentOutput out = sim.finish();

  const double tau = orbits.ltt(Mosa::m13, 0.0), d = out.adc_delay, nu0_c = constants::nu0 / constants::c;
  EXPECT_NEAR(d, 4.5, 1e-12);  // 145 taps at 16 Hz
  double max_err = 0.0;
  for (std::size_t k = 200; k < out.grid.size; ++k) {
    const double t = out.grid.time(k);
    const double rx = -nu0_c * amp * std::sin(two_pi * f * (t - d));
    const double tx = -nu0_c * amp * std::sin(two_pi * f * (t - d - tau));
    max_err = std::max({max_err, std::abs(out.beatnotes.isi[Mosa::m12][k] - rx) / (nu0_c * amp),
                        std::abs(out.beatnotes.isi[Mosa::m13][k] - tx) / (nu0_c * amp)});
    // Nothing leaks into the other interferometers or links.
    EXPECT_EQ(out.beatnotes.rfi[Mosa::m12][k], 0.0);
    EXPECT_EQ(out.beatnotes.isi[Mosa::m21][k], 0.0);
  }
  EXPECT_LT(max_err, 1e-6);
}

// A laser alone: ISI_ij = Ḋ_ij p_ji − p_ij, RFI_ij = TMI_ij = p_ik − p_ij; the backlink alone is
// identical in RFI and TMI (so ξ removes it).
TEST(Beatnotes, BenchInterferometersShareLaserAndBacklink) {
  const orbits::StaticOrbits orbits;
  const TimeGrid grid{0.0, 1.0 / 16.0, 16 * 200};
  InstrumentConfig cfg = quiet();
  cfg.levels = all_noises().levels;
  cfg.noises.laser = true;
  cfg.noises.backlink = true;
  const InstrumentOutput out = simulate_instrument(orbits, grid, NoiseKey{3, 4}, cfg);
  for (Mosa m : all_mosas)
    for (std::size_t k = 0; k < out.grid.size; ++k)
      ASSERT_EQ(out.beatnotes.rfi[m][k], out.beatnotes.tmi[m][k]);
  // Laser noise makes the ISI large (30 Hz/√Hz white: σ ≈ 30·√8 Hz at 16 Hz before the ADC).
  double ss = 0.0;
  for (std::size_t k = 0; k < out.grid.size; ++k) ss += std::pow(out.beatnotes.isi[Mosa::m12][k], 2);
  EXPECT_GT(std::sqrt(ss / static_cast<double>(out.grid.size)), 10.0);
}

TEST(Beatnotes, BlockSizeInvarianceAndSeedDeterminism) {
  const orbits::StaticOrbits orbits;
  const TimeGrid grid{0.0, 1.0 / 16.0, 16 * 300};
  const InstrumentConfig cfg = all_noises();
  const InstrumentOutput a = simulate_instrument(orbits, grid, NoiseKey{7, 8}, cfg);
  BeatnoteSimulator sim(orbits, grid, NoiseKey{7, 8}, cfg);
  for (std::size_t n : {1u, 17u, 1000u, 333u})
    if (sim.position() + n <= grid.size) sim.push(n);
  sim.push(grid.size - sim.position());
  const InstrumentOutput b = sim.finish();
  const InstrumentOutput c = simulate_instrument(orbits, grid, NoiseKey{7, 9}, cfg);
  for (Mosa m : all_mosas) {
    EXPECT_EQ(a.beatnotes.isi[m], b.beatnotes.isi[m]);
    EXPECT_EQ(a.beatnotes.tmi[m], b.beatnotes.tmi[m]);
    EXPECT_EQ(a.delays.tau[m], b.delays.tau[m]);
    EXPECT_NE(a.beatnotes.isi[m], c.beatnotes.isi[m]);
  }
}

TEST(Beatnotes, DelaysPassTheAdcUnchangedWhenConstant) {
  const orbits::StaticOrbits orbits;
  const TimeGrid grid{0.0, 1.0 / 16.0, 16 * 100};
  const InstrumentOutput out = simulate_instrument(orbits, grid, NoiseKey{}, quiet());
  const double tau = orbits.ltt(Mosa::m12, 0.0);
  for (std::size_t k = 0; k < out.grid.size; ++k) {
    ASSERT_NEAR(out.delays.tau[Mosa::m32][k], tau, 1e-12 * tau);
    ASSERT_EQ(out.delays.tau_dot[Mosa::m32][k], 0.0);
  }
  EXPECT_DOUBLE_EQ(out.delays.fs, 4.0);
  // 145 ADC taps: the first ⌈144/4⌉ = 36 outputs (9 s) would reach before t0 and are dropped.
  EXPECT_EQ(out.grid.size, grid.size / 4 - 36);
  EXPECT_DOUBLE_EQ(out.grid.t0, 9.0);
}

TEST(Beatnotes, BadInput) {
  const orbits::StaticOrbits orbits;
  InstrumentConfig cfg = quiet();
  cfg.interpolation_order = 4;
  EXPECT_ANY_THROW(BeatnoteSimulator(orbits, TimeGrid{0.0, 1.0 / 16.0, 16}, NoiseKey{}, cfg));
  cfg.interpolation_order = 31;
  cfg.decimation = 0;
  EXPECT_THROW(BeatnoteSimulator(orbits, TimeGrid{0.0, 1.0 / 16.0, 16}, NoiseKey{}, cfg), InputError);
}
