#pragma once
// simulate(SimConfig, key) → SimulationData (docs/architecture.md, data flow): the closed loop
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

#include "closedloop/constellation.hpp"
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

// inputs: the resolved parameter and orbit content of cfg (pipeline/inputs.hpp); key: the noise key.
SimulationData simulate(const SimConfig& cfg, const ResolvedInputs& inputs, NoiseKey key,
                        const Deadline& deadline = {}, const Progress& progress = {},
                        const inference::Coefficients* baked = nullptr);

// The closed loop's and the instrument's configuration and the 16 Hz physics grid of a simulation:
// what simulate() runs, and what the staging commands (`ttlsim simulate`, `ttlsim instrument`) run
// stage by stage, so a seed draws the same noise in each of them.
closedloop::ConstellationConfig constellation_config(const SimConfig& cfg, const ResolvedInputs& in,
                                                     NoiseKey key);
instrument::InstrumentConfig instrument_config(const SimConfig& cfg,
                                               const closedloop::ConstellationConfig& cc);
TimeGrid physics_grid(const SimConfig& cfg);

// The closed loop's maneuver from the scenario keys (InputError naming maneuver.<key>).
closedloop::ManeuverConfig maneuver_config(const ManeuverKeys& k);
// Default fit window of a maneuver run, in output time.
inference::FitWindow maneuver_window(const SimulationData& d);

}  // namespace ttlsim::pipeline
