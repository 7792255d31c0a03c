#pragma once
// simulate(SimConfig, key) → SimulationData (DESIGN.md data flow; issue 6 item 6): the closed loop
// of the three spacecraft at 16 Hz (closedloop::Constellation) feeds, block by block, the
// instrument's slots (instrument::BeatnoteSimulator: optical-bench and test-mass velocities, the
// drag-free residual motion), both through the same ADC to 4 Hz. The beatnotes carry no TTL: the
// analysis adds S_TTL = A_true·C after TDI (TTL does not feed back into the dynamics), so every
// coefficient set reuses one simulation. `baked` injects the TTL of one coefficient set through the
// instrument's TTL slots instead (Methods: TTL), which the reuse path is tested against.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "closedloop/maneuver.hpp"
#include "closedloop/sim_products.hpp"
#include "core/noise_stream.hpp"
#include "inference/coefficients.hpp"
#include "inference/filtering.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "orbits/orbits_factory.hpp"
#include "pipeline/lisa_config.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::pipeline {

struct SimulationData {
  SimConfig config;
  closedloop::SimProducts loop;                  // 4 Hz closed-loop outputs
  instrument::InstrumentOutput ifo;              // beatnotes and delays on the same 4 Hz grid
  std::optional<inference::Coefficients> baked;  // TTL inside ifo.beatnotes (tests only)
  std::string orbits_description;
  std::vector<std::pair<std::string, double>> timing;  // wall seconds per stage
};

// Fraction of the physics samples done, called every simulated 600 s.
using Progress = std::function<void(double fraction)>;

SimulationData simulate(const SimConfig& cfg, NoiseKey key, const Deadline& deadline = {},
                        const Progress& progress = {}, const inference::Coefficients* baked = nullptr);

// The closed loop's maneuver from the scenario keys (InputError naming maneuver.<key>).
closedloop::ManeuverConfig maneuver_config(const ManeuverKeys& k);
// Default fit window of a maneuver run (issue 7 item 3), in output time.
inference::FitWindow maneuver_window(const SimulationData& d);

// The orbits folder of orbits = "esa-trailing" (orbits_dir, $TTLSIM_ORBITS_DIR, or the shared data
// beside the source tree); InputError naming the candidates when the three OEM files are missing.
std::filesystem::path esa_orbits_dir(const SimConfig& cfg);
// The orbits of cfg.orbits (keplerian, static, or the ESA trailing OEM files of esa_orbits_dir).
orbits::OrbitsConfig orbits_config(const SimConfig& cfg);

}  // namespace ttlsim::pipeline
