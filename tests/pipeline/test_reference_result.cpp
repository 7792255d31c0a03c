// Issue 11: the result of a short but complete task (5000 s, Keplerian orbits, every noise, ADC,
// full TDI, LS + Tikhonov, equal 23 mm/rad) pinned against values stored BEFORE the speed work in
// tests/golden/pipeline/reference_task.txt, so every optimisation of the closed loop, instrument,
// TDI and inference is checked against the unoptimised code: Ĉ, σ, RMS, σ_inst, K and sums of
// the SimProducts channels, beatnotes and delays within 1e-12 relative (bit-for-bit where the
// arithmetic is unchanged; the test prints how many of the values are bit-identical).
//
// The file was written once, from the commit that added this test, by
//   TTLSIM_WRITE_REFERENCE=tests/golden/pipeline/reference_task.txt
//   build/tests/pipeline/test_pipeline --gtest_filter='ReferenceResult.*'
// (the same code path, then writing instead of comparing). Regenerate only when the physics
// changes on purpose, and say so in the commit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/analyse.hpp"
#include "pipeline/simulate.hpp"

namespace ttlsim::pipeline {
namespace {

// A named group of values compared together: each value within tol × max(|value|, scale of the
// group), the scale being the group's largest magnitude (a coefficient near zero is compared
// against the size of its vector, not against itself).
struct Group {
  std::string name;
  std::vector<double> values;
};

double sum_squares(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}
double sum(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s;
}

std::vector<Group> compute_reference_groups() {
  SimConfig cfg;
  cfg.duration = 5000.0;  // Keplerian orbits and every noise by default
  const PreparedSimulation sim(simulate(cfg, NoiseKey{20261213, 7}));
  AnalysisRequest req;
  req.config.ttl_mode = "equal";
  req.config.ttl_level = 23e-3;
  req.config.estimator_names = {"ls", "tikhonov-heuristic"};
  req.config.estimators = {Estimator::ls, Estimator::tikhonov_heuristic};
  req.config.transient = 1000.0;
  req.config.margin = 1000.0;
  const TaskResult r = analyse(sim, req);

  std::vector<Group> g;
  for (const EstimatorResult& e : r.estimators) {
    g.push_back({e.name + "/c_hat", {e.c_hat.begin(), e.c_hat.end()}});
    g.push_back({e.name + "/sigma", {e.sigma.begin(), e.sigma.end()}});
    g.push_back({e.name + "/rms", {e.rms, e.rms_eta, e.rms_phi}});
    g.push_back({e.name + "/lambda", {e.lambda}});
  }
  g.push_back({"sigma_inst", {r.sigma_inst}});
  g.push_back({"bias_k", {r.bias_k.begin(), r.bias_k.end()}});
  g.push_back({"subtraction", {r.subtraction_rms, r.subtraction_max}});

  const SimulationData& d = sim.data();
  for (const closedloop::Series& s : d.loop.series) {
    g.push_back({"loop_sumsq/" + s.name, {sum_squares(s.data)}});
    g.push_back(
        {"loop_mid/" + s.name, {s.data[s.data.size() / 2], std::sqrt(sum_squares(s.data) / s.data.size())}});
  }
  for (Mosa m : all_mosas) {
    const std::string l = std::string(name(m));
    g.push_back({"isi/" + l, {sum(d.ifo.beatnotes.isi[m]), sum_squares(d.ifo.beatnotes.isi[m])}});
    g.push_back({"rfi/" + l, {sum(d.ifo.beatnotes.rfi[m]), sum_squares(d.ifo.beatnotes.rfi[m])}});
    g.push_back({"tmi/" + l, {sum(d.ifo.beatnotes.tmi[m]), sum_squares(d.ifo.beatnotes.tmi[m])}});
    g.push_back({"tau/" + l, {sum(d.ifo.delays.tau[m]), sum(d.ifo.delays.tau_dot[m])}});
  }
  return g;
}

// ctest sets TTLSIM_SOURCE_DIR (cmake/ttlsim_module.cmake).
std::filesystem::path reference_file() {
  const char* src = std::getenv("TTLSIM_SOURCE_DIR");
  if (!src) throw std::runtime_error("TTLSIM_SOURCE_DIR is not set (run through ctest)");
  return std::filesystem::path(src) / "tests/golden/pipeline/reference_task.txt";
}

void write(const std::vector<Group>& groups, const std::string& path) {
  std::ofstream out(path);
  out << "# ttlsim reference task (tests/pipeline/test_reference_result.cpp): group count values...\n";
  for (const Group& gr : groups) {
    out << gr.name << ' ' << gr.values.size();
    char buf[40];
    for (double v : gr.values) std::snprintf(buf, sizeof buf, " %.17g", v), out << buf;
    out << '\n';
  }
}

std::map<std::string, std::vector<double>> read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::map<std::string, std::vector<double>> m;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::string key;
    std::size_t n = 0;
    is >> key >> n;
    std::vector<double> v(n);
    for (double& x : v) {
      std::string tok;
      is >> tok;
      x = std::strtod(tok.c_str(), nullptr);
    }
    m[key] = v;
  }
  return m;
}

TEST(ReferenceResult, FiveThousandSecondTaskMatchesTheStoredReference) {
  const std::vector<Group> groups = compute_reference_groups();
  if (const char* path = std::getenv("TTLSIM_WRITE_REFERENCE")) {
    write(groups, path);
    GTEST_SKIP() << "wrote the reference to " << path;
  }
  const auto stored = read(reference_file());
  ASSERT_EQ(stored.size(), groups.size()) << "the stored reference has a different set of groups";
  std::size_t n_values = 0, n_identical = 0;
  double worst = 0;
  std::string worst_name;
  for (const Group& gr : groups) {
    const auto it = stored.find(gr.name);
    ASSERT_NE(it, stored.end()) << gr.name << " is not in the stored reference";
    ASSERT_EQ(it->second.size(), gr.values.size()) << gr.name;
    double scale = 0;
    for (double v : it->second) scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < gr.values.size(); ++k) {
      const double ref = it->second[k], got = gr.values[k];
      ASSERT_TRUE(std::isfinite(got)) << gr.name << "[" << k << "]";
      ++n_values;
      if (got == ref) {
        ++n_identical;
        continue;
      }
      const double rel = std::abs(got - ref) / scale;
      if (rel > worst) worst = rel, worst_name = gr.name + "[" + std::to_string(k) + "]";
      EXPECT_LE(rel, 1e-12) << gr.name << "[" << k << "]: " << got << " vs stored " << ref;
    }
  }
  std::cout << n_identical << " of " << n_values << " values bit-identical to the stored reference; largest "
            << "relative difference " << worst << (worst_name.empty() ? "" : " (" + worst_name + ")") << "\n";
}

}  // namespace
}  // namespace ttlsim::pipeline
