// Orbits from an OrbitsConfig (what the scenario key `orbits` resolves to): every kind, and the
// errors users see.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "orbits/orbits_factory.hpp"
#include "support/input_error.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;
namespace fs = std::filesystem;

namespace {
OrbitsConfig config_of(const std::string& kind) {
  OrbitsConfig c;
  c.kind = kind;
  return c;
}

using ttlsim::testing::input_error;
}  // namespace

TEST(OrbitsFactory, KeplerianAndStatic) {
  OrbitsConfig kc = config_of("keplerian");
  kc.keplerian.arm_length = 2.4e9;
  kc.shapiro = true;
  auto k = make_orbits(kc);
  const auto* kep = dynamic_cast<const KeplerianOrbits*>(k.get());
  ASSERT_NE(kep, nullptr);
  EXPECT_EQ(kep->parameters().arm_length, 2.4e9);
  EXPECT_TRUE(kep->shapiro());
  OrbitsConfig sc = config_of("static");
  sc.keplerian.arm_length = 2e9;
  auto s = make_orbits(sc, 0.0, 86400.0);
  EXPECT_EQ(s->ltt(Mosa::m21, 10.0), 2e9 / constants::c);
}

TEST(OrbitsFactory, LisaOrbitsFileAndRange) {
  const fs::path dir = fs::temp_directory_path() / ("ttlsim_factory_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_lisa_orbits_file(KeplerianOrbits(), (dir / "o.h5").string(), TimeGrid{0.0, 1e4, 20});
  OrbitsConfig c = config_of("lisa-orbits-file");
  c.path = (dir / "o.h5").string();
  auto o = make_orbits(c, 0.0, 86400.0);
  EXPECT_NEAR(o->ltt(Mosa::m13, 5e4), KeplerianOrbits().ltt(Mosa::m13, 5e4), 1e-9);
  const std::string e = input_error([&] { make_orbits(c, 0.0, 3 * 86400.0); });
  EXPECT_NE(e.find("o.h5"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 190000] s"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 259200] s"), std::string::npos) << e;
  fs::remove_all(dir);
}

TEST(OrbitsFactory, OemFromSharedData) {
  TTLSIM_REQUIRE_SHARED(dir, "data/orbits/esa-crema-2p0-trailing");
  OrbitsConfig c = config_of("oem");
  c.oem_frame = OemFrame::file;
  for (int i = 0; i < 3; ++i)
    c.oem_paths[static_cast<std::size_t>(i)] =
        (dir / ("trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa" + std::to_string(i + 1) + ".oem"))
            .string();
  auto o = make_orbits(c, 0.0, 86400.0);
  EXPECT_EQ(o->t_begin(), 0.0);
  EXPECT_NEAR(o->breathing_angle(1, 0.0), constants::pi / 3, 0.03);
}

TEST(OrbitsFactory, BadConfigs) {
  std::string e = input_error([] { make_orbits(config_of("esa")); });
  EXPECT_NE(e.find("unknown kind 'esa'"), std::string::npos) << e;
  e = input_error([] {
    OrbitsConfig c = config_of("lisa-orbits-file");
    c.path = "/no/such.h5";
    make_orbits(c);
  });
  EXPECT_NE(e.find("/no/such.h5"), std::string::npos) << e;
  e = input_error([] {
    OrbitsConfig c = config_of("oem");
    c.oem_paths = {"/no/1.oem", "b", "c"};
    make_orbits(c);
  });
  EXPECT_NE(e.find("/no/1.oem"), std::string::npos) << e;
}
