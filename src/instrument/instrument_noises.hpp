#pragma once
// The instrument noises of the beatnote model (paper App. A; the LISA Instrument
// model in frequency units), each switchable, as streaming shaped-noise generators per MOSA.
#include <optional>
#include <span>

#include "core/indexing.hpp"
#include "core/noise_stream.hpp"
#include "core/parameters.hpp"
#include "core/shaped_noise.hpp"

namespace ttlsim::instrument {

// Which noises are simulated (all on by default).
struct NoiseSwitches {
  bool laser = true;      // six independent lasers ("six" lock)
  bool oms_isi = true;    // optical metrology, inter-spacecraft interferometer
  bool oms_rfi = true;    // optical metrology, reference interferometer
  bool oms_tmi = true;    // optical metrology, test-mass interferometer
  bool backlink = true;   // fibre backlink between the two benches of a spacecraft
  bool test_mass = true;  // test-mass acceleration noise (seen by the TMI as a velocity)
};

// One sample block of every noise for the six MOSAs.
struct NoiseBlock {
  PerMosa<std::span<double>> laser;        // p_ij [Hz]
  PerMosa<std::span<double>> oms_isi;      // [Hz]
  PerMosa<std::span<double>> oms_rfi;      // [Hz]
  PerMosa<std::span<double>> oms_tmi;      // [Hz]
  PerMosa<std::span<double>> backlink;     // ν0·b_ij [Hz]
  PerMosa<std::span<double>> tm_velocity;  // test-mass velocity noise v_tm,ij [m/s]
};

// Streaming generators of the instrument noises, one stream per noise and MOSA, named
// "instrument/<noise>/<MOSA>" under the task's noise key, so each is reproducible alone.
class InstrumentNoises {
 public:
  InstrumentNoises(NoiseKey key, const InstrumentNoise& levels, const NoiseSwitches& on, double fs);
  // Fills every span of the block with the next samples (all spans of one block have one length;
  // a switched-off noise is zero).
  void generate(const NoiseBlock& block);

 private:
  struct Channel {
    PerMosa<std::optional<ShapedNoise>> gen;
    void generate(const PerMosa<std::span<double>>& out);
  };
  Channel laser_, oms_isi_, oms_rfi_, oms_tmi_, backlink_, tm_;
};

}  // namespace ttlsim::instrument
