#pragma once
// Planning (docs/campaign-spec.md, "Planning"): the grid is expanded into scenarios, each
// scenario is split into its simulation part and analysis part (by the axis each key declares),
// scenarios with the same simulation part share one simulation, and every (simulation, seed)
// pair becomes one work unit that runs simulate() once and analyse() for each of its tasks.
//
// Keys (SHA-256, hex; docs/campaign-spec.md, "Keys"):
//   noise key   = H("ttlsim-noise-v1\n" campaign_seed seed_index sim-canonical)
//   variant key = H("ttlsim-variant-v1\n" campaign_seed seed_index analysis-canonical)
//   task key    = H("ttlsim-task-v1\n" pipeline result_version campaign_seed seed_index canonical)
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "campaign/campaign_spec.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

struct PlannedScenario {
  pipeline::Scenario values;  // defaults ⊕ base ⊕ explicit scenario ⊕ grid point
  pipeline::Scenario simulation, analysis;
  std::string canonical, simulation_canonical, analysis_canonical;
  std::size_t simulation_index = 0;  // into Plan::simulations
  std::vector<std::string> estimators;
};

struct PlannedTask {
  std::size_t id = 0;  // scenario·n_seeds + seed_index: the row in every per-task dataset
  std::size_t scenario = 0;
  std::uint64_t seed_index = 0;
  std::size_t unit = 0;
  pipeline::Key task_key, noise_key, variant_key;
};

struct WorkUnit {
  std::size_t id = 0;  // simulation·n_seeds + seed_index
  std::size_t simulation = 0;
  std::uint64_t seed_index = 0;
  std::vector<std::size_t> tasks;  // task ids, ascending
  double cost_seconds = 0;         // estimated CPU seconds (pipeline cost model)
  double memory_bytes = 0;         // estimated peak bytes on its worker (pipeline cost model)
};

struct Plan {
  std::string pipeline, result_version;
  std::uint64_t campaign_seed = 0, n_seeds = 0;
  std::uint64_t spectra_seeds = 0, timeseries_seeds = 0;  // bulk arrays for seed indices < K
  std::vector<PlannedScenario> scenarios;
  std::vector<std::string> simulations;  // canonical text of each distinct simulation part
  std::vector<PlannedTask> tasks;
  std::vector<WorkUnit> units;
  std::vector<std::string> estimators;  // union over scenarios, in first-appearance order
  double cpu_seconds = 0;               // estimated total
  double peak_memory_bytes = 0;         // estimated, per worker

  // Scheduling order: units by decreasing cost, ties by id.
  std::vector<std::size_t> schedule_order() const;
  pipeline::SimSpec sim_spec(const WorkUnit& unit, int attempt) const;
  // Asks for spectra / time series when the task's seed index is below spectra_seeds / timeseries_seeds.
  pipeline::AnalysisSpec analysis_spec(const PlannedTask& task, int attempt) const;
};

// Tasks the spec expands to (explicit scenarios × grid points × seeds), counted without expanding;
// InputError naming the spec when the count does not fit 64 bits.
std::uint64_t count_tasks(const CampaignSpec& spec);

// result_version: the pipeline's own unless given (tools planning a file written by another build).
// Every scenario is checked by the pipeline's validate() (InputError naming the spec, the scenario
// and the key) before anything runs.
Plan make_plan(const CampaignSpec& spec, const std::string* result_version = nullptr);

// One scenario as planning resolves it: the pipeline's defaults ⊕ values, split by the axis each
// key declares, with canonical texts and estimators (simulation_index left 0).
PlannedScenario resolve_scenario(const TaskPipeline& pipe, const pipeline::Scenario& values);

struct TaskKeys {
  pipeline::Key task_key, noise_key, variant_key;
};
// The three keys of scenario sc at seed_index (the formulas at the top of this file).
TaskKeys task_keys(const std::string& pipeline_name, const std::string& result_version,
                   std::uint64_t campaign_seed, std::uint64_t seed_index, const PlannedScenario& sc);

// What simulate() and analyse() are given for scenario sc at seed_index.
pipeline::SimSpec make_sim_spec(const PlannedScenario& sc, std::uint64_t campaign_seed,
                                std::uint64_t seed_index, const pipeline::Key& noise_key, int attempt);
pipeline::AnalysisSpec make_analysis_spec(const PlannedScenario& sc, std::uint64_t campaign_seed,
                                          std::uint64_t seed_index, const pipeline::Key& variant_key,
                                          int attempt);

}  // namespace ttlsim::campaign
