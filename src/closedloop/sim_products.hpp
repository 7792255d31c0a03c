#pragma once
// What the closed loop hands on (docs/architecture.md, data flow): every channel at the output
// rate (4 Hz) after the ADC (the same anti-aliasing FIR on every channel, decimation 16 Hz → 4 Hz).
// Channel names are the dataset paths below /timeseries (docs/physics-model/closedloop.md):
//   states/scI/{theta,eta,phi}[_rate]        spacecraft I jitter α_B/O [rad], ω_B/O^B [rad/s]
//   states/mosaIJ/{theta,eta,phi}[_rate]     MOSA IJ jitter about its nominal opening [rad], ω_H/B^H [rad/s]
//   dws_eta/IJ, dws_phi/IJ [_rate]           DWS angles with readout noise [rad] and their rates [rad/s]
//   mosa_eta/IJ, mosa_phi/IJ [_rate]         total MOSA angles (noise-free DWS) [rad] and rates [rad/s]
//   bench_velocity/IJ, tm_velocity/IJ        optical bench / test-mass velocity along MOSA IJ's axis [m/s]
//   mosa_eta_rate_pi3/IJ, mosa_phi_rate_pi3/IJ  optional: the noise-free DWS rates with the breathing
//                                            angle fixed at π/3 (App. F) [rad/s], after all the above
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/indexing.hpp"
#include "core/time_grid.hpp"

namespace ttlsim::closedloop {

struct Series {
  std::string name;   // path below /timeseries, e.g. "states/sc1/theta", "dws_phi_rate/12"
  std::string units;  // SI
  std::vector<double> data;
};

struct SimProducts {
  TimeGrid grid;  // output grid (4 Hz), starts after the ADC start-up (as instrument/)
  double adc_delay =
      0.0;  // group delay of the ADC [s]: output k holds the signal at grid.time(k) − adc_delay
  std::vector<Series> series;

  // The series named `name`; InputError listing the closest names if it does not exist.
  const std::vector<double>& operator[](std::string_view name) const;
  const Series* find(std::string_view name) const;
};

// Per spacecraft: the channels of SimProducts that belong to spacecraft i (1-based), in the order
// the constellation produces them (38 per spacecraft); used by both the producer and its tests.
std::vector<Series> spacecraft_channels(int sc);

// Optional per spacecraft: mosa_eta_rate_pi3/IJ, mosa_phi_rate_pi3/IJ of its left, then right MOSA.
std::vector<Series> pi3_channels(int sc);
inline constexpr std::size_t n_pi3_channels_per_sc = 4;

// Number of channels per spacecraft and the offsets of the per-MOSA channels within them.
inline constexpr std::size_t n_sc_channels = 6;     // theta, eta, phi and their rates
inline constexpr std::size_t n_mosa_channels = 16;  // per MOSA, see spacecraft_channels()
inline constexpr std::size_t n_channels_per_sc = n_sc_channels + 2 * n_mosa_channels;
namespace channel {
inline constexpr std::size_t state = 0;  // θ, η, φ; +3: rates
inline constexpr std::size_t dws_eta = 6, dws_phi = 7, dws_eta_rate = 8, dws_phi_rate = 9;
inline constexpr std::size_t mosa_eta = 10, mosa_phi = 11, mosa_eta_rate = 12, mosa_phi_rate = 13;
inline constexpr std::size_t bench_velocity = 14, tm_velocity = 15;
}  // namespace channel

}  // namespace ttlsim::closedloop
