// `ttlsim orbits`: what the orbits feed into the equations of motion over long times (App. G,
// Fig. long-term-changes): per spacecraft the breathing angle φ_b,i (the angle between its two
// arms), the angular velocity ω_O/J of its orbital frame O_i relative to the inertial frame J, and
// the spacecraft positions, sampled every --step seconds. One time-series group per orbit kind
// (docs/timeseries-layout.md; results-schema/README.md, "Orbit export"):
//   /orbits/<kind>                 attrs fs, t0, size, description
//     breathing_angle/{1,2,3}      (N,)   rad
//     omega_J/{1,2,3}              (N, 3) rad/s   ω_O/J in J components
//     omega_O/{1,2,3}              (N, 3) rad/s   the same in O_i components (x bisector, z normal)
//     position/{1,2,3}             (N, 3) m       spacecraft position in J
#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "io/timeseries.hpp"
#include "orbits/orbits_factory.hpp"
#include "pipeline/inputs.hpp"
#include "pipeline/lisa_config.hpp"
#include "pipeline/simulate.hpp"

namespace ttlsim::app {

namespace {

struct OrbitsArgs {
  std::vector<std::string> kinds{"esa-trailing"};
  std::string orbits_dir;
  double duration = 3.15576e7;  // one Julian year [s]
  double step = 86400.0;        // [s]
  std::string out = "orbits.h5";
};

orbits::OrbitsConfig config_of(const std::string& kind, const std::string& orbits_dir) {
  if (kind != "esa-trailing" && kind != "keplerian")
    throw InputError("ttlsim orbits: --orbits " + kind + " is not one of esa-trailing, keplerian");
  pipeline::SimConfig sc;
  sc.orbits = kind;
  sc.orbits_dir = orbits_dir;
  return pipeline::orbits_config(sc);  // the files and folder a task of that scenario would use
}

void write_orbit(io::File& f, const std::string& kind, const OrbitsArgs& a) {
  const std::size_t n = static_cast<std::size_t>(std::floor(a.duration / a.step + 1e-9)) + 1;
  const TimeGrid grid{0.0, a.step, n};
  const auto orb = orbits::make_orbits(config_of(kind, a.orbits_dir), grid.t0, grid.time(n - 1));
  const std::string g = "orbits/" + kind;
  io::write_time_grid(f, g, grid);
  f.set_attr(g, "description", orb->description());
  for (int i = 1; i <= 3; ++i) {
    std::vector<double> phi(n), w_j(3 * n), w_o(3 * n), x(3 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = grid.time(k);
      phi[k] = orb->breathing_angle(i, t);
      const orbits::Vec3 w = orb->omega_OJ(i, t);
      const orbits::Vec3 wo = orb->frame_O(i, t) * w;
      const orbits::Vec3 p = orb->position(i, t);
      for (int c = 0; c < 3; ++c) {
        w_j[3 * k + c] = w[c];
        w_o[3 * k + c] = wo[c];
        x[3 * k + c] = p[c];
      }
    }
    const std::string id = std::to_string(i);
    io::write_time_grid(f, g + "/breathing_angle", grid);
    io::write_series(f, g + "/breathing_angle", id, phi, "rad");
    for (const auto& [name, data, units] :
         {std::tuple{"omega_J", &w_j, "rad/s"}, std::tuple{"omega_O", &w_o, "rad/s"},
          std::tuple{"position", &x, "m"}}) {
      io::write_time_grid(f, g + "/" + name, grid);
      f.write(g + "/" + name + "/" + id, data->data(), {n, 3}, units);
    }
  }
  spdlog::info("orbits: {} ({}), {} samples every {} s", kind, orb->description(), n, a.step);
}

void run(const OrbitsArgs& a) {
  refuse_campaign_results(a.out, "--out");
  if (!(a.step > 0) || !std::isfinite(a.step))
    throw InputError("ttlsim orbits: --step " + std::to_string(a.step) + " s must be > 0");
  if (!(a.duration >= 0) || !std::isfinite(a.duration))
    throw InputError("ttlsim orbits: --duration " + std::to_string(a.duration) + " s must be ≥ 0");
  io::File f = io::File::create(a.out);
  for (const std::string& kind : a.kinds) write_orbit(f, kind, a);
  f.set_attr("/", "generator", std::string("ttlsim orbits"));
  f.close();
  spdlog::info("orbits: wrote {}", a.out);
}

}  // namespace

void register_orbits(CLI::App& app) {
  auto args = std::make_shared<OrbitsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "orbits", "Breathing angles and orbital-frame angular velocity over long times (App. G)");
  cmd->add_option("--orbits", args->kinds, "orbit kinds: esa-trailing, keplerian (repeatable)")
      ->capture_default_str();
  cmd->add_option("--orbits-dir", args->orbits_dir,
                  "folder of the ESA OEM files (default: $TTLSIM_ORBITS_DIR, the shared data)");
  cmd->add_option("--duration", args->duration, "time span from the orbits' t0 [s]")->capture_default_str();
  cmd->add_option("--step", args->step, "sampling step [s]")->capture_default_str();
  cmd->add_option("--out", args->out, "output HDF5 file")->capture_default_str();
  cmd->callback([args] { run(*args); });
}

}  // namespace ttlsim::app
