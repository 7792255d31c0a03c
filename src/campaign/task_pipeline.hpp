#pragma once
// The one interface a pipeline implements to run under the campaign runner. The runner calls
// simulate() once per work unit (one distinct simulation × one seed) and analyse() once per
// analysis variant on its result; everything a task returns is a pipeline::TaskResult.
// Pipelines are looked up by name (campaign.pipeline in the spec); pipeline_registry.cpp lists them.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/task_result.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

// What simulate() hands to analyse(): owned by the runner, opaque to it.
class Simulation {
 public:
  virtual ~Simulation() = default;
};

class TaskPipeline {
 public:
  virtual ~TaskPipeline() = default;
  virtual std::string name() const = 0;
  // Changes whenever a code change alters any result; part of every task key, so resume refuses
  // to mix results of two versions (docs/campaign-spec.md, "Changing a campaign").
  virtual std::string result_version() const = 0;
  // Every scenario key the pipeline accepts, with its axis, units, range and default.
  virtual const std::vector<pipeline::KeySpec>& keys() const = 0;

  virtual std::unique_ptr<Simulation> simulate(const pipeline::SimSpec& spec,
                                               const pipeline::Deadline& deadline) const = 0;
  virtual pipeline::TaskResult analyse(const Simulation& sim, const pipeline::AnalysisSpec& spec,
                                       const pipeline::Deadline& deadline) const = 0;
  // Estimator names a variant evaluates, in output order (fixes the results file layout).
  virtual std::vector<std::string> estimators(const pipeline::Scenario& analysis) const = 0;

  // Cost model (planning, longest-first scheduling): CPU seconds and peak bytes on one worker.
  virtual double simulate_seconds(const pipeline::Scenario& simulation) const = 0;
  virtual double analyse_seconds(const pipeline::Scenario& analysis) const = 0;
  virtual double peak_memory_bytes(const pipeline::Scenario& simulation) const = 0;
};

// The pipeline registered under name; InputError naming the known pipelines otherwise.
const TaskPipeline& find_pipeline(std::string_view name);
std::vector<std::string> pipeline_names();

}  // namespace ttlsim::campaign
