#include "app/scenario_args.hpp"

#include "app/cli_checks.hpp"
#include "campaign/task_pipeline.hpp"

namespace ttlsim::app {

CLI::Option* add_scenario_options(CLI::App* cmd, ScenarioArgs& a, const std::string& config_help) {
  CLI::Option* config = cmd->add_option("--config", a.config, config_help)->check(readable_file);
  cmd->add_option("--set", a.set,
                  "override a scenario key: dotted.key=TOML-literal, a bare word is a string (repeatable)");
  add_unsigned_option(
      cmd, "--seed", a.seed,
      "seed index: the noise of campaign task `seed` (the same in run, simulate, instrument)");
  add_unsigned_option(cmd, "--campaign-seed", a.campaign_seed, "campaign seed");
  return config;
}

campaign::SingleTask resolve_task(const ScenarioArgs& a) {
  const pipeline::TaskPipeline& p = campaign::find_pipeline("lisa");
  return campaign::single_task(p, campaign::read_scenario_file(a.config, a.set, p), a.campaign_seed, a.seed);
}

}  // namespace ttlsim::app
