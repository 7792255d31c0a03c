#include "campaign/plan.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "campaign/canonical.hpp"
#include "campaign/sha256.hpp"

namespace ttlsim::campaign {

namespace {
std::string key_header(const char* tag, std::uint64_t campaign_seed, std::uint64_t seed_index) {
  return std::string(tag) + "\ncampaign_seed=" + std::to_string(campaign_seed) +
         "\nseed_index=" + std::to_string(seed_index) + "\n";
}
}  // namespace

Plan make_plan(const CampaignSpec& spec, const std::string* result_version) {
  const TaskPipeline& pipe = spec.task_pipeline();
  Plan plan;
  plan.pipeline = pipe.name();
  plan.result_version = result_version ? *result_version : pipe.result_version();
  plan.campaign_seed = spec.seed;
  plan.n_seeds = spec.n_seeds;

  pipeline::Scenario defaults;
  for (const auto& k : pipe.keys()) defaults[k.path] = k.default_value;
  auto overlay = [](pipeline::Scenario s, const pipeline::Scenario& top) {
    for (const auto& [k, v] : top) s[k] = v;
    return s;
  };
  const pipeline::Scenario base = overlay(defaults, spec.base);
  const std::vector<pipeline::Scenario> explicit_list =
      spec.scenarios.empty() ? std::vector<pipeline::Scenario>{{}} : spec.scenarios;

  std::size_t n_points = 1;
  for (const auto& axis : spec.grid) n_points *= axis.values.size();

  std::map<std::string, std::size_t> sim_index;
  for (const auto& ex : explicit_list) {
    for (std::size_t p = 0; p < n_points; ++p) {
      PlannedScenario sc;
      sc.values = overlay(base, ex);
      // Mixed-radix digits of p, first axis slowest.
      std::size_t rest = p;
      for (std::size_t a = spec.grid.size(); a-- > 0;) {
        const auto& axis = spec.grid[a];
        sc.values[axis.key] = axis.values[rest % axis.values.size()];
        rest /= axis.values.size();
      }
      for (const auto& k : pipe.keys())
        (k.axis == pipeline::Axis::simulation ? sc.simulation : sc.analysis)[k.path] = sc.values.at(k.path);
      sc.canonical = canonical_text(sc.values);
      sc.simulation_canonical = canonical_text(sc.simulation);
      sc.analysis_canonical = canonical_text(sc.analysis);
      auto [it, inserted] = sim_index.emplace(sc.simulation_canonical, plan.simulations.size());
      if (inserted) plan.simulations.push_back(sc.simulation_canonical);
      sc.simulation_index = it->second;
      sc.estimators = pipe.estimators(sc.analysis);
      for (const auto& e : sc.estimators)
        if (std::find(plan.estimators.begin(), plan.estimators.end(), e) == plan.estimators.end())
          plan.estimators.push_back(e);
      plan.scenarios.push_back(std::move(sc));
    }
  }

  plan.units.resize(plan.simulations.size() * spec.n_seeds);
  for (std::size_t u = 0; u < plan.units.size(); ++u) {
    plan.units[u].id = u;
    plan.units[u].simulation = u / spec.n_seeds;
    plan.units[u].seed_index = u % spec.n_seeds;
  }
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    const auto& sc = plan.scenarios[s];
    for (std::uint64_t seed = 0; seed < spec.n_seeds; ++seed) {
      PlannedTask t;
      t.id = plan.tasks.size();
      t.scenario = s;
      t.seed_index = seed;
      t.unit = sc.simulation_index * spec.n_seeds + seed;
      t.noise_key = sha256(key_header("ttlsim-noise-v1", spec.seed, seed) + sc.simulation_canonical);
      t.variant_key = sha256(key_header("ttlsim-variant-v1", spec.seed, seed) + sc.analysis_canonical);
      t.task_key = sha256(key_header("ttlsim-task-v1", spec.seed, seed) + "pipeline=" + plan.pipeline +
                          "\nresult_version=" + plan.result_version + "\n" + sc.canonical);
      plan.units[t.unit].tasks.push_back(t.id);
      plan.tasks.push_back(t);
    }
  }
  for (auto& u : plan.units) {
    std::sort(u.tasks.begin(), u.tasks.end());
    const auto& first = plan.scenarios[plan.tasks[u.tasks.front()].scenario];
    u.cost_seconds = pipe.simulate_seconds(first.simulation);
    for (auto t : u.tasks)
      u.cost_seconds += pipe.analyse_seconds(plan.scenarios[plan.tasks[t].scenario].analysis);
    plan.cpu_seconds += u.cost_seconds;
    plan.peak_memory_bytes = std::max(plan.peak_memory_bytes, pipe.peak_memory_bytes(first.simulation));
  }
  return plan;
}

std::vector<std::size_t> Plan::schedule_order() const {
  std::vector<std::size_t> order(units.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return units[a].cost_seconds > units[b].cost_seconds;
  });
  return order;
}

pipeline::SimSpec Plan::sim_spec(const WorkUnit& unit, int attempt) const {
  const auto& task = tasks[unit.tasks.front()];
  const auto& sc = scenarios[task.scenario];
  pipeline::SimSpec s;
  s.values = sc.simulation;
  s.canonical = sc.simulation_canonical;
  s.campaign_seed = campaign_seed;
  s.seed_index = unit.seed_index;
  s.noise_key = task.noise_key;
  s.attempt = attempt;
  return s;
}

pipeline::AnalysisSpec Plan::analysis_spec(const PlannedTask& task, int attempt) const {
  const auto& sc = scenarios[task.scenario];
  pipeline::AnalysisSpec a;
  a.values = sc.analysis;
  a.canonical = sc.analysis_canonical;
  a.campaign_seed = campaign_seed;
  a.seed_index = task.seed_index;
  a.variant_key = task.variant_key;
  a.attempt = attempt;
  return a;
}

}  // namespace ttlsim::campaign
