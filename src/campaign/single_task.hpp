#pragma once
// One task outside a campaign, exactly as a campaign would run it (`ttlsim run --config FILE
// [--set k=v]... --seed N --campaign-seed S`): the scenario file holds scenario keys the way a
// campaign's [base] does (docs/campaign-spec.md, "Single task"), and single_task() resolves them with
// the same code as make_plan, so its noise, truth and task keys and canonical texts equal those of
// the corresponding task in a one-scenario campaign.
#include <cstdint>
#include <string>
#include <vector>

#include "campaign/task_pipeline.hpp"
#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

// The explicit scenario keys of a TOML file (nested tables or dotted keys, e.g. `duration = 86400`,
// `[ttl] mode = "equal"`), then the overrides in order (a later one wins). Each override is
// `dotted.key=VALUE`, VALUE a TOML literal (`3600`, `2e-10`, `true`, `["ls","tikhonov-fixed"]`,
// `"equal"`); a VALUE that is not valid TOML is taken as a string (`ttl.mode=equal`).
// Pipeline defaults are not filled in (single_task does that). An empty path reads no file.
// An unknown key, a wrong type or a value out of range is an InputError naming the file and line
// (or "--set"), the key and what is allowed.
pipeline::Scenario read_scenario_file(const std::string& path, const std::vector<std::string>& overrides,
                                      const TaskPipeline& p);

struct SingleTask {
  pipeline::SimSpec sim;            // values, canonical, inputs, campaign_seed, seed_index, noise_key
  pipeline::AnalysisSpec analysis;  // values, canonical, ..., truth_key; no bulk outputs requested
  std::vector<std::string> estimators;
  std::string parameters;  // canonical parameter text of the resolved inputs
  pipeline::Key task_key;  // includes p.name() and p.result_version()
};

// values: explicit keys (defaults are filled in from p.keys()), already validated.
SingleTask single_task(const TaskPipeline& p, const pipeline::Scenario& values, std::uint64_t campaign_seed,
                       std::uint64_t seed_index);

}  // namespace ttlsim::campaign
