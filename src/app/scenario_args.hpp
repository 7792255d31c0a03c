#pragma once
// The scenario a task command runs (`ttlsim run`, `simulate`, `instrument`): one scenario file, `--set`
// overrides, a seed and a campaign seed, resolved exactly as a campaign resolves its task `seed`
// (campaign::single_task), so the three commands read the same keys and draw the same noise.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "campaign/single_task.hpp"

namespace ttlsim::app {

struct ScenarioArgs {
  std::string config;
  std::vector<std::string> set;
  std::uint64_t seed = 0;
  std::uint64_t campaign_seed = 0;
};

// --config (config_help says what it holds), --set, --seed and --campaign-seed.
CLI::Option* add_scenario_options(CLI::App* cmd, ScenarioArgs& a, const std::string& config_help);

// The LISA pipeline's task of a: keys checked, inputs read, keys derived.
campaign::SingleTask resolve_task(const ScenarioArgs& a);

}  // namespace ttlsim::app
