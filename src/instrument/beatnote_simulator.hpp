#pragma once
// Beatnote frequency fluctuations of the six MOSAs (paper Methods: TDI, App. A; the LISA
// Instrument model in frequency units), simulated at the physics rate and passed through the ADC.
//
// "Other beam minus local beam", for MOSA ij with adjacent MOSA ik, in Hz:
//   distant_ij = (1 − τ̇_ij)·D_ij[p_ji − (ν0/c)(TTL_tx,ji − ẋ_ji)] − (ν0/c)(TTL_rx,ij − ẋ_ij)
//   ISI_ij = distant_ij − p_ij + N_isi,ij
//   RFI_ij = (p_ik + ν0 b_ij) − p_ij + N_rfi,ij
//   TMI_ij = (p_ik + ν0 b_ij) − p_ij + (2ν0/c)(ẋ_ij − v_tm,ij) + N_tmi,ij
// with p the laser frequency fluctuations, ẋ the optical-bench velocity along the link, v_tm the
// test-mass velocity (its acceleration noise included), TTL the tilt-to-length path-length rates
// (TTL_rx,ij = C^Rx_ij·α̇_ij, TTL_tx,ji = C^Tx_ji·α̇_ji in m/s, so that the readout carries
// S_TTL = −(ν0/c)·Σ C·α̇, paper Methods: TTL). D_ij x(t) = x(t − τ_ij(t)) by Lagrange interpolation.
//
// Every channel — beatnotes and the delays τ, τ̇ themselves — goes through the same ADC
// (anti-aliasing FIR + decimation), so TDI on the outputs stays consistent. Output sample k holds
// the filtered input at physics sample (k + warm-up)·decimation, i.e. it lags by adc_delay.
#include <span>
#include <vector>

#include "core/indexing.hpp"
#include "core/noise_stream.hpp"
#include "core/parameters.hpp"
#include "core/time_grid.hpp"
#include "dsp/decimator.hpp"
#include "instrument/instrument_noises.hpp"
#include "orbits/orbits.hpp"
#include "tdi/delays.hpp"
#include "tdi/intermediary.hpp"

namespace ttlsim::instrument {

struct InstrumentConfig {
  InstrumentNoise levels;  // App. A levels (params/lisa.toml [noise.instrument])
  NoiseSwitches noises;
  int decimation = 4;            // ADC: physics rate → output rate (16 Hz → 4 Hz)
  std::vector<double> adc_taps;  // anti-aliasing FIR; empty: default_adc_taps(fs)
  int interpolation_order = 31;  // Lagrange order of the propagation delay (odd)
  bool doppler = true;           // (1 − τ̇) on the propagated beam; false only to test the tests
};

// Kaiser low-pass of LISA Instrument: 240 dB, pass 1.1 Hz, stop 2.9 Hz (145 taps at 16 Hz).
std::vector<double> default_adc_taps(double fs);

// Optional per-MOSA inputs for one block at the physics rate; an empty span means zero.
struct SlotBlock {
  PerMosa<std::span<const double>> bench_velocity;  // ẋ_ij [m/s]
  PerMosa<std::span<const double>> tm_velocity;     // v_tm,ij, without the test-mass noise [m/s]
  PerMosa<std::span<const double>> ttl_rx;          // TTL_rx,ij: MOSA ij receiving [m/s]
  PerMosa<std::span<const double>> ttl_tx;          // TTL_tx,ij: MOSA ij transmitting (acts in link ji) [m/s]
};

struct InstrumentOutput {
  tdi::Beatnotes beatnotes;  // [Hz] at the output rate
  tdi::Delays delays;        // ADC-filtered τ_ij [s] and τ̇_ij [s/s] at the output rate
  // Output grid, dt·decimation. It starts after the ADC start-up (the first outputs whose filter
  // window would reach before the physics t0 are dropped): grid.t0 = t0 + ⌈(taps − 1)/decimation⌉·dt.
  TimeGrid grid;
  double adc_delay = 0.0;  // group delay of the ADC filter [s] (every channel shares it)
};

// Streaming simulator: push() the physics samples block by block (the slots arrive from the
// closed loop that way), then finish(). Memory holds only the output-rate series.
class BeatnoteSimulator {
 public:
  BeatnoteSimulator(const orbits::Orbits& orbits, TimeGrid physics_grid, NoiseKey key, InstrumentConfig cfg);

  // Simulates the next n physics samples; every non-empty slot span must hold n values.
  void push(std::size_t n, const SlotBlock& slots = {});
  std::size_t position() const { return position_; }
  // The outputs; throws unless every sample of the physics grid was pushed.
  InstrumentOutput finish();

 private:
  void emit_block(std::size_t n, const SlotBlock& slots);

  const orbits::Orbits& orbits_;
  TimeGrid grid_;
  InstrumentConfig cfg_;
  InstrumentNoises noises_;
  std::size_t position_ = 0;
  std::size_t preroll_ = 0;  // laser samples before t0 (the first beams received were emitted then)
  // Emitted beam p − (ν0/c)(TTL_tx − ẋ) of every MOSA; line_[m][j] is physics sample line_start_ + j.
  PerMosa<std::vector<double>> line_;
  std::int64_t line_start_ = 0;
  std::size_t history_ = 0;  // samples kept behind the newest one
  // ADC of channel kind·6 + MOSA, kinds: ISI, RFI, TMI, τ, τ̇.
  std::vector<dsp::DecimatingFir> adc_;
  InstrumentOutput out_;
  // Work buffers of emit_block, kept between blocks (no freshly zero-filled pages per block).
  std::vector<std::vector<double>> noise_;  // 6 noises × 6 MOSAs
  std::vector<double> mu_, w_, delayed_, isi_, rfi_, tmi_;
  std::vector<std::int64_t> start_;
};

// A whole run without slots (noise-only instrument), in blocks.
InstrumentOutput simulate_instrument(const orbits::Orbits& orbits, TimeGrid physics_grid, NoiseKey key,
                                     const InstrumentConfig& cfg);

}  // namespace ttlsim::instrument
