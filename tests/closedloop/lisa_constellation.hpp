#pragma once
// The three-spacecraft configuration the closed-loop tests start from: the shipped parameters and
// DFACS (params/lisa.toml) and the 16 Hz ADC filter, with noise from `key`.
#include "closedloop/constellation.hpp"
#include "control/dfacs_config.hpp"
#include "core/parameters.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "support/shared_data.hpp"

namespace ttlsim::testing {

inline closedloop::ConstellationConfig lisa_constellation(NoiseKey key) {
  closedloop::ConstellationConfig c;
  c.params = load_parameters(shipped_params());
  c.dfacs = control::load_dfacs(shipped_params());
  c.key = key;
  c.adc_taps = instrument::default_adc_taps(16.0);
  return c;
}

}  // namespace ttlsim::testing
