// ttlsim-bench task --duration S: one whole LISA task timed stage by stage — closed loop
// + instrument (pipeline::simulate), TDI inputs (PreparedSimulation), assemble (TDI of the 24
// regressors and the readout, band-pass, QR), solve, bulk spectra — then the analysis of one extra
// coefficient set on the same simulation (the campaign's reuse path). Wall and CPU seconds per
// stage, peak RSS from getrusage; one JSON object on stdout (or --json FILE). Nothing is asserted.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/analyse.hpp"
#include "pipeline/inputs.hpp"
#include "pipeline/simulate.hpp"

namespace {

using namespace ttlsim;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  std::pair<double, double> lap() {
    const auto w = std::chrono::steady_clock::now();
    const double c = cpu_seconds();
    const std::pair<double, double> r{std::chrono::duration<double>(w - wall).count(), c - cpu};
    wall = w, cpu = c;
    return r;
  }
};

struct Args {
  double duration = 86400.0;
  std::string orbits = "esa-trailing";
  std::uint64_t seed = 0;
  std::string json;
};

int run_task(const Args& a) {
  pipeline::SimConfig cfg;
  cfg.duration = a.duration;
  cfg.orbits = a.orbits;
  pipeline::AnalysisRequest req;
  req.config.ttl_mode = "equal";
  req.config.ttl_level = 23e-3;
  req.config.estimator_names = {"ls", "tikhonov-heuristic"};
  req.config.estimators = {pipeline::Estimator::ls, pipeline::Estimator::tikhonov_heuristic};
  // A short run cannot hold the automatic App. B margin and transient: scale them down.
  if (a.duration < 20000.0) req.config.transient = req.config.margin = 0.1 * a.duration;

  nlohmann::json stages = nlohmann::json::array();
  const auto record = [&](const std::string& name, std::pair<double, double> t) {
    stages.push_back({{"stage", name}, {"wall_s", t.first}, {"cpu_s", t.second}});
    std::cerr << "ttlsim-bench: " << name << ": wall " << t.first << " s, CPU " << t.second << " s\n";
  };
  const double load_before = load_average();
  Clock clock;
  const Clock total;
  pipeline::SimulationData data = pipeline::simulate(cfg, pipeline::resolve_inputs(cfg), NoiseKey{0, a.seed});
  const std::vector<std::pair<std::string, double>> inner = data.timing;
  record("closed loop + instrument", clock.lap());
  const pipeline::PreparedSimulation sim(std::move(data));
  record("tdi inputs", clock.lap());
  const pipeline::TaskResult r = pipeline::analyse(sim, req);
  const auto first = clock.lap();
  for (const auto& [stage, wall] : r.timing) stages.push_back({{"stage", stage}, {"wall_s", wall}});
  record("analyse (first set: assemble + solve)", first);
  pipeline::AnalysisRequest extra = req;
  extra.config.ttl_level = 11e-3;
  const pipeline::TaskResult r2 = pipeline::analyse(sim, extra);
  record("analyse (one extra coefficient set)", clock.lap());
  pipeline::AnalysisRequest bulk = req;
  bulk.want_spectra = true;
  const pipeline::TaskResult r3 = pipeline::analyse(sim, bulk);
  record("analyse (with bulk spectra)", clock.lap());
  const Clock end;
  const double total_wall = std::chrono::duration<double>(end.wall - total.wall).count();

  nlohmann::json simulate_inner = nlohmann::json::object();
  for (const auto& [stage, wall] : inner) simulate_inner[stage] = wall;
  const nlohmann::json out = {
      {"benchmark", "task"},
      {"duration_s", a.duration},
      {"orbits", a.orbits},
      {"stages", stages},
      {"simulate_wall_s", simulate_inner},
      {"total_wall_s", total_wall},
      {"total_cpu_s", end.cpu - total.cpu},
      {"peak_rss_mib", peak_rss_mib()},
      {"load_average_before", load_before},
      {"load_average_after", load_average()},
      {"ls_rms", r.estimators.front().rms},
      {"extra_set_ls_rms", r2.estimators.front().rms},
      {"n_spectra", r3.spectra.size()},
  };
  if (a.json.empty())
    std::cout << out.dump() << std::endl;
  else
    std::ofstream(a.json) << out.dump(2) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ttlsim-bench: whole-task benchmarks (wall and CPU per stage, peak RSS)"};
  app.require_subcommand(1);
  Args a;
  CLI::App* task = app.add_subcommand("task", "one LISA task: closed loop + instrument, TDI, fit, bulk");
  task->add_option("--duration", a.duration, "simulated duration [s]")->check(CLI::PositiveNumber);
  task->add_option("--orbits", a.orbits, "keplerian or esa-trailing");
  task->add_option("--seed", a.seed, "seed index");
  task->add_option("--json", a.json, "write the JSON summary to this file instead of stdout");
  CLI11_PARSE(app, argc, argv);
  try {
    return run_task(a);
  } catch (const std::exception& e) {
    std::cerr << "ttlsim-bench: " << e.what() << "\n";
    return 1;
  }
}
