// The plan's CPU estimate for the physics pipeline follows what the pipeline actually shares
// (docs/campaign-spec.md, "Planning"): one simulation per work unit, one fit assembly per distinct
// filter/window/basis among its variants, a coefficient set for every other variant, bulk spectra
// only for the seeds that store them, all linear in the simulated duration.
#include <gtest/gtest.h>

#include "campaign/campaign_spec.hpp"
#include "campaign/plan.hpp"

using namespace ttlsim;

namespace {

campaign::Plan plan_of(const std::string& body) {
  return campaign::make_plan(campaign::parse_campaign_spec(
      "[campaign]\nname = \"cost\"\npipeline = \"lisa\"\nseed = 1\nseeds = 2\n" + body, "cost.toml"));
}

double unit_cost(const campaign::Plan& p, std::size_t unit) { return p.units.at(unit).cost_seconds; }

}  // namespace

TEST(PlanCost, TtlLevelSweepCostsAboutOneSimulationPerSeed) {
  // 8 TTL levels × 3 estimators on one simulation per seed.
  const auto one = plan_of(
      "[base]\nduration = 86400\nestimators = [\"ls\", \"tikhonov-heuristic\", \"tikhonov-fixed\"]\n");
  const auto sweep = plan_of(
      "[base]\nduration = 86400\nestimators = [\"ls\", \"tikhonov-heuristic\", \"tikhonov-fixed\"]\n"
      "[[grid]]\nkey = \"ttl.level\"\nvalues = [1e-4, 3e-4, 1e-3, 2.3e-3, 5e-3, 1e-2, 2.3e-2, 5e-2]\n");
  ASSERT_EQ(sweep.units.size(), 2u);
  ASSERT_EQ(sweep.units[0].tasks.size(), 8u);
  EXPECT_GT(unit_cost(sweep, 0), unit_cost(one, 0));
  EXPECT_LT(unit_cost(sweep, 0), 1.1 * unit_cost(one, 0));
}

TEST(PlanCost, EachDistinctFilterAssemblesItsOwnFit) {
  const auto one = plan_of("[base]\nduration = 86400\n");
  const auto two =
      plan_of("[base]\nduration = 86400\n[[grid]]\nkey = \"filter.f_low\"\nvalues = [1e-2, 1.5e-2]\n");
  const auto same_fit =
      plan_of("[base]\nduration = 86400\n[[grid]]\nkey = \"lambda\"\nvalues = [1e-10, 2e-10]\n");
  ASSERT_EQ(two.units[0].tasks.size(), 2u);
  const double assemble = unit_cost(two, 0) - unit_cost(one, 0);
  EXPECT_GT(assemble, 0.2 * unit_cost(one, 0));  // an assembly is a sizeable part of a task
  EXPECT_LT(unit_cost(same_fit, 0) - unit_cost(one, 0), 0.01 * unit_cost(one, 0));
}

TEST(PlanCost, SpectraAreChargedOnlyToTheSeedsThatStoreThem) {
  const auto p = plan_of("[storage]\nspectra_seeds = 1\n[base]\nduration = 86400\n");
  const auto q = plan_of("[base]\nduration = 86400\n");
  EXPECT_GT(unit_cost(p, 0), unit_cost(p, 1));
  EXPECT_DOUBLE_EQ(unit_cost(p, 1), unit_cost(q, 1));
}

TEST(PlanCost, ScalesLinearlyWithDuration) {
  const auto day = plan_of("[base]\nduration = 86400\n");
  const auto quarter = plan_of("[base]\nduration = 21600\n");
  EXPECT_NEAR(unit_cost(quarter, 0), 0.25 * unit_cost(day, 0), 1e-12 * unit_cost(day, 0));
  EXPECT_NEAR(quarter.peak_memory_bytes, 0.25 * day.peak_memory_bytes, 1.0);
}
