// `ttlsim simulate`: the closed loop of the three spacecraft (closedloop::Constellation) of one
// scenario and seed — the closed-loop stage of `ttlsim run`, with the same resolution and noise key — written
// as SimProducts in the time-series layout (docs/timeseries-layout.md; docs/physics-model/closedloop.md) with
// the Welch ASD of every channel:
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
#include "app/output_provenance.hpp"
#include "app/scenario_args.hpp"
#include "campaign/single_task.hpp"
#include "campaign/task_pipeline.hpp"
#include "closedloop/constellation.hpp"
#include "core/stopwatch.hpp"
#include "dsp/welch.hpp"
#include "io/timeseries.hpp"
#include "pipeline/inputs.hpp"
#include "pipeline/lisa_pipeline.hpp"
#include "pipeline/simulate.hpp"

namespace ttlsim::app {

namespace {

struct SimulateArgs : ScenarioArgs {
  std::string out = "sim.h5";
};

// Analysis keys a scenario sets explicitly: accepted (one scenario file serves every command) and
// reported, since this command stops before the analysis.
void report_unused(const ScenarioArgs& a, const pipeline::TaskPipeline& p) {
  const pipeline::Scenario values = campaign::read_scenario_file(a.config, a.set, p);
  std::string unused;
  for (const auto& k : p.keys())
    if (k.axis == pipeline::Axis::analysis && values.contains(k.path))
      unused += (unused.empty() ? "" : ", ") + k.path;
  if (!unused.empty()) spdlog::info("simulate: analysis keys not used by this command: {}", unused);
}

void run(const SimulateArgs& a) {
  refuse_campaign_results(a.out, "--out");
  const campaign::SingleTask task = resolve_task(a);
  report_unused(a, campaign::find_pipeline("lisa"));
  const pipeline::SimConfig sc = pipeline::sim_config(task.sim.values);
  const int navg = pipeline::analysis_config(task.analysis.values).spectra_navg;
  const closedloop::ConstellationConfig cfg =
      pipeline::constellation_config(sc, *task.sim.inputs, pipeline::generator_key(task.sim.noise_key));
  const TimeGrid grid = pipeline::physics_grid(sc);
  const auto orbits = pipeline::orbits_of(sc, *task.sim.inputs, grid.t0, grid.t_end() + 60.0);
  spdlog::info(
      "simulate: {} s at {} Hz on {}, DWS readout {:.3g} rad/√Hz, seed {} (campaign seed {}), noise key {}",
      sc.duration, grid.fs(), orbits->description(), sc.dws_noise, a.seed, a.campaign_seed,
      task.sim.noise_key.hex().substr(0, 12));
  const auto start = SteadyClock::now();
  const closedloop::SimProducts prod = closedloop::simulate_constellation(*orbits, grid, cfg);
  spdlog::info("simulate: {} outputs at {} Hz in {:.2f} s", prod.grid.size, prod.grid.fs(),
               seconds_since(start));

  io::File f = io::File::create(a.out);
  io::write_time_grid(f, "timeseries", prod.grid);
  std::set<std::string> groups;
  for (const closedloop::Series& s : prod.series) {
    const std::string group = "timeseries/" + s.name.substr(0, s.name.rfind('/'));
    if (groups.insert(group).second) io::write_time_grid(f, group, prod.grid);
    io::write_series(f, group, s.name.substr(s.name.rfind('/') + 1), s.data, s.units);
  }
  f.set_attr("timeseries", "adc_delay", prod.adc_delay);
  dsp::WelchOptions w;
  w.navg = static_cast<std::size_t>(navg);
  w.detrend = dsp::Detrend::window_mean;  // as the task's stored spectra (pipeline/bulk.cpp)
  for (const closedloop::Series& s : prod.series) {
    const dsp::Spectrum sp = dsp::welch(s.data, prod.grid.fs(), w);
    const std::string g = "spectra/" + s.name;
    f.write(g + "/f", sp.f, "Hz");
    f.write(g + "/asd", sp.asd(), s.units + "/sqrt(Hz)");
  }
  f.set_attr("spectra", "window", std::string("nuttall4"));
  f.set_attr("spectra", "navg", static_cast<std::int64_t>(navg));
  write_provenance(f, "ttlsim simulate", task.parameters, task.sim.noise_key);
  f.write_string("config/scenario", task.sim.canonical);
  f.set_attr("/", "config", a.config);
  f.set_attr("/", "orbits", orbits->description());
  f.set_attr("/", "seed", static_cast<std::int64_t>(a.seed));
  f.set_attr("/", "campaign_seed", static_cast<std::int64_t>(a.campaign_seed));
  f.set_attr("/", "dws_noise", sc.dws_noise);
  f.close();
  spdlog::info("simulate: wrote {}", a.out);
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "Closed-loop simulation of the three spacecraft (SimProducts)");
  add_scenario_options(cmd, *args,
                       "scenario file (the keys of `ttlsim run` and a campaign's [base]; analysis keys are "
                       "accepted and reported as unused); none: the defaults");
  cmd->add_option("--out", args->out, "output HDF5 file")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
