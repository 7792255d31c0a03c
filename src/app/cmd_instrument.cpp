// `ttlsim instrument`: simulate the interferometer beatnotes (ISI, RFI, TMI) of the six MOSAs with
// the App. A instrument noises on given orbits, through the ADC, and write them with the delays in
// the time-series layout (docs/timeseries-layout.md) — the input `ttlsim tdi` needs.
#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"
#include "core/stopwatch.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "io/timeseries.hpp"
#include "orbits/orbits_factory.hpp"

namespace ttlsim::app {

namespace {

struct InstrumentArgs {
  std::string orbits = "keplerian";
  std::vector<std::string> oem;
  double duration = 86400.0;
  std::uint64_t seed = 0;
  std::uint64_t campaign_seed = 0;
  std::string params;
  std::vector<std::string> noises{"all"};
  std::string out = "beatnotes.h5";
};

instrument::NoiseSwitches parse_noises(const std::vector<std::string>& names) {
  instrument::NoiseSwitches s{false, false, false, false, false, false};
  for (const std::string& n : names) {
    if (n == "all")
      s = instrument::NoiseSwitches{};
    else if (n == "laser")
      s.laser = true;
    else if (n == "oms_isi")
      s.oms_isi = true;
    else if (n == "oms_rfi")
      s.oms_rfi = true;
    else if (n == "oms_tmi")
      s.oms_tmi = true;
    else if (n == "backlink")
      s.backlink = true;
    else if (n == "test_mass")
      s.test_mass = true;
    else if (n != "none")
      throw InputError("--noises: unknown noise '" + n +
                       "' (allowed: all, none, laser, oms_isi, oms_rfi, oms_tmi, backlink, test_mass)");
  }
  return s;
}

orbits::OrbitsConfig orbits_config(const InstrumentArgs& a) {
  orbits::OrbitsConfig c;
  if (!a.oem.empty()) {
    if (a.oem.size() != 3) throw InputError("--oem needs three files (spacecraft 1, 2, 3)");
    c.kind = "oem";
    for (std::size_t i = 0; i < 3; ++i) c.oem_paths[i] = a.oem[i];
  } else if (a.orbits == "keplerian" || a.orbits == "static") {
    c.kind = a.orbits;
  } else {
    c.kind = "lisa-orbits-file";
    c.path = a.orbits;
  }
  return c;
}

void run(const InstrumentArgs& a) {
  refuse_campaign_results(a.out, "--out");
  if (!(a.duration > 0.0) || a.duration > 10.0 * constants::sidereal_year)
    throw InputError("--duration = " + std::to_string(a.duration) + " s, allowed (0, 10 years]");
  const Parameters params =
      a.params.empty() ? load_parameters(default_parameter_path()) : load_parameters(a.params);
  instrument::InstrumentConfig cfg;
  cfg.levels = params.instrument;
  cfg.noises = parse_noises(a.noises);

  const TimeGrid grid{0.0, 1.0 / constants::fs_physics,
                      static_cast<std::size_t>(std::llround(a.duration * constants::fs_physics))};
  const auto orbits = orbits::make_orbits(orbits_config(a), grid.t0, grid.t_end());
  spdlog::info("instrument: {} s at {} Hz on {}, noise key ({}, {})", a.duration, grid.fs(),
               orbits->description(), a.campaign_seed, a.seed);
  const auto start = SteadyClock::now();
  const instrument::InstrumentOutput out =
      instrument::simulate_instrument(*orbits, grid, NoiseKey{a.campaign_seed, a.seed}, cfg);
  const double seconds = seconds_since(start);
  spdlog::info("instrument: {} output samples at {} Hz in {:.2f} s", out.grid.size, out.grid.fs(), seconds);

  io::File f = io::File::create(a.out);
  for (const char* g :
       {"timeseries/isi", "timeseries/rfi", "timeseries/tmi", "timeseries/delay", "timeseries/delay_rate"})
    io::write_time_grid(f, g, out.grid);
  io::write_link_series(f, "timeseries/isi", out.beatnotes.isi, "Hz");
  io::write_link_series(f, "timeseries/rfi", out.beatnotes.rfi, "Hz");
  io::write_link_series(f, "timeseries/tmi", out.beatnotes.tmi, "Hz");
  io::write_link_series(f, "timeseries/delay", out.delays.tau, "s");
  io::write_link_series(f, "timeseries/delay_rate", out.delays.tau_dot, "1");
  std::ostringstream noises;
  for (const std::string& n : a.noises) noises << n << ' ';
  f.set_attr("/", "generator", "ttlsim instrument");
  f.set_attr("/", "orbits", orbits->description());
  f.set_attr("/", "parameters", params.source.string());
  f.set_attr("/", "noises", noises.str());
  f.set_attr("/", "seed", static_cast<std::int64_t>(a.seed));
  f.set_attr("/", "campaign_seed", static_cast<std::int64_t>(a.campaign_seed));
  f.set_attr("/", "adc_delay", out.adc_delay);
  f.close();
  spdlog::info("instrument: wrote {}", a.out);
}

}  // namespace

void register_instrument(CLI::App& app) {
  auto args = std::make_shared<InstrumentArgs>();
  CLI::App* cmd =
      app.add_subcommand("instrument", "Simulate beatnotes and delays (instrument noises only, no jitter)");
  cmd->add_option("--orbits", args->orbits, "keplerian | static | a LISA Orbits HDF5 file")
      ->capture_default_str();
  cmd->add_option("--oem", args->oem, "three CCSDS OEM files (spacecraft 1, 2, 3) instead of --orbits")
      ->expected(3);
  cmd->add_option("--duration", args->duration, "simulated time [s]")->capture_default_str();
  add_unsigned_option(cmd, "--seed", args->seed, "seed index (task key of the noise streams)");
  add_unsigned_option(cmd, "--campaign-seed", args->campaign_seed, "campaign seed of the noise streams");
  cmd->add_option("--params", args->params, "parameter file (default: params/lisa.toml)");
  cmd->add_option("--noises", args->noises,
                  "noises to simulate: all, none, laser, oms_isi, oms_rfi, oms_tmi, "
                  "backlink, test_mass")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output HDF5 file")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
