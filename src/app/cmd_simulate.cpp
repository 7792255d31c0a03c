// `ttlsim simulate`: the closed loop of the three spacecraft (closedloop::Constellation) for one
// configuration and seed, written as SimProducts in the time-series layout
// (docs/timeseries-layout.md; docs/physics-model/closedloop.md) with the Welch ASD of every channel:
//   /timeseries                 attrs fs, t0, size (4 Hz ADC output grid), adc_delay
//     states/sc1/theta …        every series of closedloop::SimProducts, units attribute; every
//     dws_phi_rate/12 …         leaf group also carries fs, t0, size
//   /spectra/<same name>/f, asd Welch (Nuttall4, N_avg = spectra_navg) [Hz], [units/√Hz]
#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "closedloop/constellation.hpp"
#include "closedloop/simulation_config.hpp"
#include "control/dfacs_config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"
#include "core/stopwatch.hpp"
#include "dsp/welch.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "io/timeseries.hpp"

namespace ttlsim::app {

namespace {

struct SimulateArgs {
  std::string config;
  std::vector<std::string> set;
  std::uint64_t seed = 0;
  std::uint64_t campaign_seed = 0;
  std::string out = "sim.h5";
};

void run(const SimulateArgs& a) {
  refuse_campaign_results(a.out, "--out");
  const closedloop::SimulationConfig sc = closedloop::load_simulation_config(a.config, a.set);
  const std::filesystem::path params_file = sc.params.empty() ? default_parameter_path() : sc.params;
  closedloop::ConstellationConfig cfg;
  cfg.params = load_parameters(params_file);
  cfg.dfacs = control::load_dfacs(params_file);
  if (sc.dws_noise) cfg.params.sensing.dws_eta = cfg.params.sensing.dws_phi = *sc.dws_noise;
  cfg.noise = sc.noise;
  cfg.orbit_step = sc.orbit_step;
  cfg.key = NoiseKey{a.campaign_seed, a.seed};
  cfg.adc_taps = instrument::default_adc_taps(constants::fs_physics);

  const TimeGrid grid{0.0, 1.0 / constants::fs_physics,
                      static_cast<std::size_t>(std::llround(sc.duration * constants::fs_physics))};
  const auto orbits = orbits::make_orbits(sc.orbits, grid.t0, grid.t_end());
  spdlog::info("simulate: {} s at {} Hz on {}, DWS readout {:.3g}/{:.3g} rad/√Hz, noise {}, key ({}, {})",
               sc.duration, grid.fs(), orbits->description(), cfg.params.sensing.dws_eta,
               cfg.params.sensing.dws_phi, sc.noise ? "on" : "off", a.campaign_seed, a.seed);
  const auto start = SteadyClock::now();
  const closedloop::SimProducts p = closedloop::simulate_constellation(*orbits, grid, cfg);
  const double seconds = seconds_since(start);
  spdlog::info("simulate: {} outputs at {} Hz in {:.2f} s", p.grid.size, p.grid.fs(), seconds);

  io::File f = io::File::create(a.out);
  io::write_time_grid(f, "timeseries", p.grid);
  std::set<std::string> groups;
  for (const closedloop::Series& s : p.series) {
    const std::string group = "timeseries/" + s.name.substr(0, s.name.rfind('/'));
    if (groups.insert(group).second) io::write_time_grid(f, group, p.grid);
    io::write_series(f, group, s.name.substr(s.name.rfind('/') + 1), s.data, s.units);
  }
  f.set_attr("timeseries", "adc_delay", p.adc_delay);
  dsp::WelchOptions w;
  w.navg = static_cast<std::size_t>(sc.spectra_navg);
  w.detrend = dsp::Detrend::window_mean;  // as the task's stored spectra (pipeline/bulk.cpp)
  for (const closedloop::Series& s : p.series) {
    const dsp::Spectrum sp = dsp::welch(s.data, p.grid.fs(), w);
    const std::string g = "spectra/" + s.name;
    f.write(g + "/f", sp.f, "Hz");
    f.write(g + "/asd", sp.asd(), s.units + "/sqrt(Hz)");
  }
  f.set_attr("spectra", "window", std::string("nuttall4"));
  f.set_attr("spectra", "navg", static_cast<std::int64_t>(sc.spectra_navg));
  f.set_attr("/", "generator", std::string("ttlsim simulate"));
  f.set_attr("/", "config", sc.source);
  f.set_attr("/", "orbits", orbits->description());
  f.set_attr("/", "parameters", params_file.string());
  f.set_attr("/", "seed", static_cast<std::int64_t>(a.seed));
  f.set_attr("/", "campaign_seed", static_cast<std::int64_t>(a.campaign_seed));
  f.set_attr("/", "dws_noise_eta", cfg.params.sensing.dws_eta);
  f.set_attr("/", "dws_noise_phi", cfg.params.sensing.dws_phi);
  f.close();
  spdlog::info("simulate: wrote {}", a.out);
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "Closed-loop simulation of the three spacecraft (SimProducts)");
  cmd->add_option("--config", args->config,
                  "simulation config (TOML: duration, params, dws_noise, [orbits], ...)")
      ->required()
      ->check(readable_file);
  cmd->add_option("--set", args->set, "override a config key: dotted.key=TOML-literal (repeatable)");
  add_unsigned_option(cmd, "--seed", args->seed, "seed index (task key of the noise streams)");
  add_unsigned_option(cmd, "--campaign-seed", args->campaign_seed, "campaign seed of the noise streams");
  cmd->add_option("--out", args->out, "output HDF5 file")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
