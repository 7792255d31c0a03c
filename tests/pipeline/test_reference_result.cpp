// The result of a short but complete task (5000 s, Keplerian orbits, every noise, ADC, full TDI,
// LS + Tikhonov, equal 23 mm/rad), resolved and keyed exactly as `ttlsim run --seed 7
// --campaign-seed 20261213` would (campaign::single_task), pinned against the values stored in
// tests/golden/pipeline/reference_task.txt: Ĉ, σ, RMS, σ_inst, K and sums of the SimProducts channels,
// beatnotes and delays within 1e-12 relative (the test prints how many are bit-identical). Every
// optimisation of the closed loop, instrument, TDI and inference is checked against it.
//
// It also enforces the result_version rule (docs/campaign-spec.md, "Result version"): the file
// records the result_version it was made with, which must be the pipeline's, and the digest of its
// values must be the one tests/golden/pipeline/result_versions.txt registers for that version — so
// results cannot change without a new result_version (a new line there, never an edited one).
//
// Regenerate (only when results change on purpose, in a commit of its own that says why), from the
// source tree, with TTLSIM_WRITE_REFERENCE=tests/golden/pipeline/reference_task.txt and
// TTLSIM_SOURCE_DIR=$PWD set, by running build/tests/pipeline/test_pipeline
// --gtest_filter='ReferenceResult.*'; then add the printed `result_version digest` line to
// result_versions.txt.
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

#include "campaign/sha256.hpp"
#include "campaign/single_task.hpp"
#include "campaign/task_pipeline.hpp"
#include "pipeline/analyse.hpp"
#include "pipeline/lisa_pipeline.hpp"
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

const TaskPipeline& lisa() { return campaign::find_pipeline("lisa"); }

std::vector<Group> compute_reference_groups() {
  const Scenario values = campaign::read_scenario_file(
      "",
      {"duration=5000", "orbits=keplerian", "ttl.mode=equal", "ttl.level=23e-3",
       "estimators=[\"ls\",\"tikhonov-heuristic\"]", "filter.transient=1000", "filter.margin=1000"},
      lisa());
  const campaign::SingleTask task = campaign::single_task(lisa(), values, 20261213, 7);
  const PreparedSimulation sim(
      simulate(sim_config(task.sim.values), *task.sim.inputs, generator_key(task.sim.noise_key)));
  AnalysisRequest req;
  req.config = analysis_config(task.analysis.values);
  req.truth_key = generator_key(task.analysis.truth_key);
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

// The value lines of the reference file (what the version registry's digest covers).
std::string value_lines(const std::vector<Group>& groups) {
  std::string text;
  for (const Group& gr : groups) {
    text += gr.name + ' ' + std::to_string(gr.values.size());
    char buf[40];
    for (double v : gr.values) std::snprintf(buf, sizeof buf, " %.17g", v), text += buf;
    text += '\n';
  }
  return text;
}

void write(const std::vector<Group>& groups, const std::string& path) {
  std::ofstream out(path);
  out << "# ttlsim reference task (tests/pipeline/test_reference_result.cpp): group count values...\n";
  out << "# result_version " << lisa().result_version() << "\n";
  out << value_lines(groups);
  std::cout << "register in result_versions.txt: " << lisa().result_version() << " "
            << campaign::sha256(value_lines(groups)).hex() << "\n";
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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

// The stored reference was made by this result_version, and its values are those registered for it.
void expect_registered_version(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  const std::string tag = "# result_version ";
  const auto at = text.find(tag);
  ASSERT_NE(at, std::string::npos) << file << " records no result_version";
  const std::string version = text.substr(at + tag.size(), text.find('\n', at) - at - tag.size());
  EXPECT_EQ(version, lisa().result_version())
      << "the pipeline's result_version changed: regenerate the reference (see the top of this file)";
  std::string values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] != '#') values += line + '\n';
  std::map<std::string, std::string> registered;
  std::istringstream reg(read_text(file.parent_path() / "result_versions.txt"));
  for (std::string line; std::getline(reg, line);) {
    std::istringstream is(line);
    std::string v, digest;
    if (line.empty() || line[0] == '#' || !(is >> v >> digest)) continue;
    EXPECT_FALSE(registered.contains(v)) << "result_versions.txt registers " << v << " twice";
    registered[v] = digest;
  }
  ASSERT_TRUE(registered.contains(version)) << "result_versions.txt does not register " << version;
  EXPECT_EQ(registered.at(version), campaign::sha256(values).hex())
      << "the stored reference differs from the one registered for " << version
      << ": results changed without a result_version bump";
}

TEST(ReferenceResult, FiveThousandSecondTaskMatchesTheStoredReference) {
  const std::vector<Group> groups = compute_reference_groups();
  if (const char* path = std::getenv("TTLSIM_WRITE_REFERENCE")) {
    write(groups, path);
    GTEST_SKIP() << "wrote the reference to " << path;
  }
  const auto stored = read(reference_file());
  ASSERT_EQ(stored.size(), groups.size()) << "the stored reference has a different set of groups";
  expect_registered_version(reference_file());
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
