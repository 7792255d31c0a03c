// The `ttlsim simulate` configuration: keys, defaults, --set overrides with TOML literals, and
// errors that name the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "closedloop/simulation_config.hpp"
#include "core/error.hpp"

using namespace ttlsim;
using closedloop::parse_simulation_config;

namespace {

std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  try {
    parse_simulation_config(text, "/base", "cfg.toml", set);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SimulationConfig, KeysAndDefaults) {
  const auto c = parse_simulation_config(
      "duration = 1000.0\nparams = \"p/lisa.toml\"\ndws_noise = 0\n[orbits]\nkind = \"static\"\n", "/base",
      "cfg.toml");
  EXPECT_EQ(c.duration, 1000.0);
  EXPECT_EQ(c.params, std::filesystem::path("/base/p/lisa.toml"));
  ASSERT_TRUE(c.dws_noise.has_value());
  EXPECT_EQ(*c.dws_noise, 0.0);
  EXPECT_EQ(c.orbits.kind, "static");
  EXPECT_TRUE(c.noise);
  EXPECT_EQ(c.spectra_navg, 5);
  const auto d = parse_simulation_config("", "/base", "cfg.toml");
  EXPECT_EQ(d.duration, 86400.0);
  EXPECT_FALSE(d.dws_noise.has_value());
  EXPECT_EQ(d.orbits.kind, "keplerian");
  EXPECT_TRUE(d.params.empty());
}

TEST(SimulationConfig, SetOverridesWithTomlLiterals) {
  const auto c = parse_simulation_config("duration = 1000.0\n", "/base", "cfg.toml",
                                         {"duration=2e4", "dws_noise=1e-10", "orbits.kind=\"static\"",
                                          "orbits.arm_length=2.6e9", "noise=false"});
  EXPECT_EQ(c.duration, 2e4);
  EXPECT_EQ(*c.dws_noise, 1e-10);
  EXPECT_EQ(c.orbits.kind, "static");
  EXPECT_EQ(c.orbits.keplerian.arm_length, 2.6e9);
  EXPECT_FALSE(c.noise);
}

TEST(SimulationConfig, ErrorsNameFileAndKey) {
  EXPECT_NE(error_of("durration = 5.0\n").find("cfg.toml: unknown key 'durration'"), std::string::npos);
  EXPECT_NE(error_of("duration = -5.0\n").find("duration"), std::string::npos);
  EXPECT_NE(error_of("dws_noise = -1e-10\n").find("dws_noise"), std::string::npos);
  EXPECT_NE(error_of("noise = 1\n").find("'noise'"), std::string::npos);
  EXPECT_NE(error_of("[orbits]\nkind = \"static\"\nbogus = 1\n").find("bogus"), std::string::npos);
  EXPECT_NE(error_of("", {"orbits.kind=static"}).find("not a TOML literal"), std::string::npos);
  EXPECT_NE(error_of("", {"nokey"}).find("key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"foo=1"}).find("unknown key 'foo'"), std::string::npos);
  EXPECT_NE(error_of("duration = \n").find("cfg.toml"), std::string::npos);
}
