// `ttlsim instrument`: the interferometer beatnotes (ISI, RFI, TMI) of the six MOSAs with the App. A
// instrument noises on a scenario's orbits, through the ADC, written with the delays in the
// time-series layout (docs/timeseries-layout.md) — the input `ttlsim tdi` needs. The instrument stage
// of `ttlsim run` without the closed loop's jitter: the same resolution and noise key as a task.
#include <spdlog/spdlog.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "app/output_provenance.hpp"
#include "app/scenario_args.hpp"
#include "campaign/single_task.hpp"
#include "campaign/task_pipeline.hpp"
#include "core/stopwatch.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "io/timeseries.hpp"
#include "pipeline/inputs.hpp"
#include "pipeline/lisa_pipeline.hpp"
#include "pipeline/simulate.hpp"

namespace ttlsim::app {

namespace {

struct InstrumentArgs : ScenarioArgs {
  std::string out = "beatnotes.h5";
};

void run(const InstrumentArgs& a) {
  refuse_campaign_results(a.out, "--out");
  const campaign::SingleTask task = resolve_task(a);
  const pipeline::SimConfig sc = pipeline::sim_config(task.sim.values);
  const NoiseKey key = pipeline::generator_key(task.sim.noise_key);
  const instrument::InstrumentConfig cfg =
      pipeline::instrument_config(sc, pipeline::constellation_config(sc, *task.sim.inputs, key));
  const TimeGrid grid = pipeline::physics_grid(sc);
  const auto orbits = pipeline::orbits_of(sc, *task.sim.inputs, grid.t0, grid.t_end() + 60.0);
  spdlog::info("instrument: {} s at {} Hz on {}, seed {} (campaign seed {}), noise key {}", sc.duration,
               grid.fs(), orbits->description(), a.seed, a.campaign_seed,
               task.sim.noise_key.hex().substr(0, 12));
  const auto start = SteadyClock::now();
  const instrument::InstrumentOutput out = instrument::simulate_instrument(*orbits, grid, key, cfg);
  spdlog::info("instrument: {} output samples at {} Hz in {:.2f} s", out.grid.size, out.grid.fs(),
               seconds_since(start));

  io::File f = io::File::create(a.out);
  for (const char* g :
       {"timeseries/isi", "timeseries/rfi", "timeseries/tmi", "timeseries/delay", "timeseries/delay_rate"})
    io::write_time_grid(f, g, out.grid);
  io::write_link_series(f, "timeseries/isi", out.beatnotes.isi, "Hz");
  io::write_link_series(f, "timeseries/rfi", out.beatnotes.rfi, "Hz");
  io::write_link_series(f, "timeseries/tmi", out.beatnotes.tmi, "Hz");
  io::write_link_series(f, "timeseries/delay", out.delays.tau, "s");
  io::write_link_series(f, "timeseries/delay_rate", out.delays.tau_dot, "1");
  write_provenance(f, "ttlsim instrument", task.parameters, task.sim.noise_key);
  f.write_string("config/scenario", task.sim.canonical);
  f.set_attr("/", "config", a.config);
  f.set_attr("/", "orbits", orbits->description());
  f.set_attr("/", "seed", static_cast<std::int64_t>(a.seed));
  f.set_attr("/", "campaign_seed", static_cast<std::int64_t>(a.campaign_seed));
  f.set_attr("/", "adc_delay", out.adc_delay);
  f.close();
  spdlog::info("instrument: wrote {}", a.out);
}

}  // namespace

void register_instrument(CLI::App& app) {
  auto args = std::make_shared<InstrumentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "instrument",
      "Beatnotes and delays of a scenario (instrument noises only, no jitter): the instrument "
      "stage of `ttlsim run`");
  add_scenario_options(cmd, *args,
                       "scenario file (the keys of `ttlsim run`: duration, orbits, noise.*, params, ...); "
                       "none: the defaults");
  cmd->add_option("--out", args->out, "output HDF5 file")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
