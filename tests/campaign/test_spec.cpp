// Campaign spec parsing (errors name file, line and key), grid expansion, grouping and keys.
#include <gtest/gtest.h>

#include "campaign/campaign_spec.hpp"
#include "campaign/plan.hpp"

using namespace ttlsim;
using campaign::parse_campaign_spec;

namespace {

const char* header = R"(
[campaign]
name = "t"
seed = 7
seeds = 3
pipeline = "synthetic"
)";

std::string error_of(const std::string& text) {
  try {
    parse_campaign_spec(text, "spec.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CampaignSpec, ParsesBaseGridAndScenarios) {
  const auto spec = parse_campaign_spec(std::string(header) + R"(
[base]
duration = 3600
ttl.mode = "equal"
[base.maneuver]
type = "sine"
[[grid]]
key = "ttl.level"
values = [0.0, 0.023]
[[grid]]
key = "dws_noise"
linspace = [0.0, 3e-10, 4]
[[scenarios]]
estimators = ["ls"]
[[scenarios]]
estimators = ["ls", "tikhonov-fixed"]
)",
                                        "spec.toml");
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_EQ(spec.n_seeds, 3u);
  EXPECT_EQ(std::get<double>(spec.base.at("duration")), 3600.0);
  EXPECT_EQ(std::get<std::string>(spec.base.at("maneuver.type")), "sine");
  ASSERT_EQ(spec.grid.size(), 2u);
  ASSERT_EQ(spec.grid[1].values.size(), 4u);
  EXPECT_EQ(std::get<double>(spec.grid[1].values[0]), 0.0);
  EXPECT_EQ(std::get<double>(spec.grid[1].values[1]), 1e-10);
  EXPECT_EQ(std::get<double>(spec.grid[1].values[3]), 3e-10);
  EXPECT_EQ(spec.scenarios.size(), 2u);

  const auto plan = campaign::make_plan(spec);
  // 2 explicit × 2 levels × 4 noises.
  ASSERT_EQ(plan.scenarios.size(), 16u);
  EXPECT_EQ(plan.tasks.size(), 48u);
  // Only dws_noise is a simulation axis: 4 distinct simulations, 12 units of 4 tasks each.
  EXPECT_EQ(plan.simulations.size(), 4u);
  EXPECT_EQ(plan.units.size(), 12u);
  for (const auto& u : plan.units) EXPECT_EQ(u.tasks.size(), 4u);
  EXPECT_EQ(plan.estimators, (std::vector<std::string>{"ls", "tikhonov-fixed"}));
  // First axis slowest: scenario 1 has level 0 and the second noise value.
  EXPECT_EQ(std::get<double>(plan.scenarios[1].values.at("ttl.level")), 0.0);
  EXPECT_EQ(std::get<double>(plan.scenarios[1].values.at("dws_noise")), 1e-10);
  EXPECT_EQ(std::get<double>(plan.scenarios[4].values.at("ttl.level")), 0.023);
}

TEST(CampaignSpec, LogspaceIsPowersOfTen) {
  const auto spec = parse_campaign_spec(std::string(header) + R"(
[[grid]]
key = "dws_noise"
logspace = [-11, -9, 3]
)",
                                        "spec.toml");
  ASSERT_EQ(spec.grid[0].values.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<double>(spec.grid[0].values[0]), 1e-11);
  EXPECT_DOUBLE_EQ(std::get<double>(spec.grid[0].values[1]), 1e-10);
  EXPECT_DOUBLE_EQ(std::get<double>(spec.grid[0].values[2]), 1e-9);
}

TEST(CampaignSpec, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(std::string(header) + "[base]\nttl.levle = 1\n").rfind("spec.toml:8:", 0), 0u)
      << error_of(std::string(header) + "[base]\nttl.levle = 1\n");
  EXPECT_NE(error_of(std::string(header) + "[base]\nttl.levle = 1\n").find("'base.ttl.levle': unknown"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[base]\ndws_noise = -1\n").find("spec.toml:8:"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[base]\ndws_noise = -1\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[base]\nttl.mode = \"weird\"\n").find("allowed: equal, random"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(header) + "[[grid]]\nkey = \"dws_noise\"\nvalues = []\n").find("empty grid axis"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[base\n").find("malformed TOML"), std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[campaign2]\n").find("unknown top-level key"), std::string::npos);
  EXPECT_NE(error_of("[campaign]\nname = \"x\"\nseed = 1\n").find("campaign.seeds"), std::string::npos);
  EXPECT_NE(
      error_of(std::string(header) + "[[grid]]\nkey = \"nope\"\nvalues = [1]\n").find("not a scenario key"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[[grid]]\nkey = \"dws_noise\"\nvalues = [1e-10]\n[[grid]]\nkey = "
                                           "\"dws_noise\"\nvalues = [1e-10]\n")
                .find("swept twice"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(header) + "[base]\nestimators = [\"ls\", 3]\n").find("must be a string"),
            std::string::npos);
}

TEST(CampaignPlan, NoiseKeyIgnoresAnalysisSettingsTaskKeyDoesNot) {
  auto plan_for = [](const std::string& extra) {
    return campaign::make_plan(parse_campaign_spec(std::string(header) + "[base]\n" + extra, "spec.toml"));
  };
  const auto a = plan_for("ttl.level = 0.01\n");
  const auto b = plan_for("ttl.level = 0.02\n");
  const auto c = plan_for("ttl.level = 0.01\ndws_noise = 1e-10\n");
  const auto a2 = plan_for("ttl.level = 1e-2\n");
  for (std::size_t t = 0; t < a.tasks.size(); ++t) {
    EXPECT_EQ(a.tasks[t].noise_key, b.tasks[t].noise_key);
    EXPECT_FALSE(a.tasks[t].task_key == b.tasks[t].task_key);
    EXPECT_FALSE(a.tasks[t].truth_key == b.tasks[t].truth_key);
    EXPECT_FALSE(a.tasks[t].noise_key == c.tasks[t].noise_key);
    // 0.01 and 1e-2 are the same number, so the same task.
    EXPECT_EQ(a.tasks[t].task_key, a2.tasks[t].task_key);
  }
  // Seeds differ in every key.
  EXPECT_FALSE(a.tasks[0].noise_key == a.tasks[1].noise_key);
  EXPECT_FALSE(a.tasks[0].task_key == a.tasks[1].task_key);
}

TEST(CampaignPlan, TruthKeyDependsOnlyOnSeedsModeAndLevel) {
  auto plan_for = [](const std::string& extra) {
    return campaign::make_plan(
        parse_campaign_spec(std::string(header) + "[base]\nttl.mode = \"random\"\n" + extra, "spec.toml"));
  };
  const auto a = plan_for("ttl.level = 0.01\n");
  const auto estimators = plan_for("ttl.level = 0.01\nestimators = [\"ls\", \"tikhonov-fixed\"]\n");
  const auto lambda = plan_for("ttl.level = 0.01\ntikhonov.lambda = 0.5\n");
  const auto noise = plan_for("ttl.level = 0.01\ndws_noise = 1e-10\n");
  const auto level = plan_for("ttl.level = 0.02\n");
  for (std::size_t t = 0; t < a.tasks.size(); ++t) {
    EXPECT_EQ(a.tasks[t].truth_key, estimators.tasks[t].truth_key);
    EXPECT_EQ(a.tasks[t].truth_key, lambda.tasks[t].truth_key);
    EXPECT_EQ(a.tasks[t].truth_key, noise.tasks[t].truth_key);
    EXPECT_FALSE(a.tasks[t].truth_key == level.tasks[t].truth_key);
    EXPECT_FALSE(a.tasks[t].truth_key == a.tasks[t].noise_key);
  }
  EXPECT_FALSE(a.tasks[0].truth_key == a.tasks[1].truth_key);
}

TEST(CampaignPlan, LongestFirst) {
  const auto spec = parse_campaign_spec(std::string(header) + R"(
[[grid]]
key = "synthetic.sleep"
values = [0.0, 2.0, 1.0]
)",
                                        "spec.toml");
  const auto plan = campaign::make_plan(spec);
  const auto order = plan.schedule_order();
  ASSERT_EQ(order.size(), 9u);
  // Units of simulation 1 (sleep 2 s) first, then simulation 2 (1 s), then simulation 0.
  EXPECT_EQ(plan.units[order[0]].simulation, 1u);
  EXPECT_EQ(plan.units[order[3]].simulation, 2u);
  EXPECT_EQ(plan.units[order[8]].simulation, 0u);
  EXPECT_EQ(order[0], 3u);
}

TEST(CampaignPlan, BulkOutputsAreRequestedForTheFirstKSeedsOnly) {
  // header: 3 seeds. Spectra for seeds 0, 1; time series for seed 0.
  const auto plan = campaign::make_plan(
      parse_campaign_spec(std::string(header) + "[storage]\nspectra_seeds = 2\ntimeseries_seeds = "
                                                "1\n[[grid]]\nkey = \"ttl.level\"\nvalues = [0.0, 0.1]\n",
                          "spec.toml"));
  ASSERT_EQ(plan.tasks.size(), 6u);
  for (const auto& t : plan.tasks) {
    const auto a = plan.analysis_spec(t, 1);
    EXPECT_EQ(a.want_spectra, t.seed_index < 2) << t.id;
    EXPECT_EQ(a.want_timeseries, t.seed_index < 1) << t.id;
  }
  EXPECT_NE(error_of(std::string(header) + "[storage]\nspectra_seeds = -1\n")
                .find("spec.toml:8:17: key 'storage.spectra_seeds': = -1 is out of range [0, 100000000]"),
            std::string::npos)
      << error_of(std::string(header) + "[storage]\nspectra_seeds = -1\n");
}
