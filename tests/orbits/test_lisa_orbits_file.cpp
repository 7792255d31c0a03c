// LISA Orbits HDF5 files: an independent numpy/scipy reference file read by ttlsim, the round
// trip writer → reader, the file link order, and bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "io/hdf5_file.hpp"
#include "orbit_checks.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "orbits/lisa_orbits_file.hpp"
#include "support/input_error.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;
namespace fs = std::filesystem;

namespace {

fs::path tmp(const std::string& name) {
  return fs::temp_directory_path() / ("ttlsim_orbits_" + std::to_string(::getpid()) + "_" + name);
}

using ttlsim::testing::input_error;

// A small valid file to damage in the bad-input tests.
fs::path small_file(const std::string& name) {
  const fs::path p = tmp(name);
  write_lisa_orbits_file(KeplerianOrbits(), p.string(), TimeGrid{0.0, 1e4, 10});
  return p;
}
}  // namespace

TEST(LisaOrbitsFile, ReadsAnIndependentScipyReference) {
  if (std::system("/usr/bin/python3 -c 'import h5py, scipy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with h5py and scipy not available";
  const fs::path p = tmp("scipy_reference.h5");
  const fs::path script = ::ttlsim::testing::source_dir() / "tests/orbits/keplerian_reference.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + p.string() + " 0 1e4 20").c_str()), 0);
  const LisaOrbitsFile file(p.string());
  const KeplerianOrbits kepler;
  EXPECT_EQ(file.size(), 20u);
  EXPECT_EQ(file.t_end(), 19e4);
  for (int k = 0; k < 20; ++k) {
    const double t = 1e4 * k;
    for (int sc = 1; sc <= 3; ++sc) {
      EXPECT_LT((file.position(sc, t) - kepler.position(sc, t)).norm(), 1e-2) << "sc " << sc << " t " << t;
      EXPECT_LT((file.velocity(sc, t) - kepler.velocity(sc, t)).norm(), 1e-9);
      // At the last sample a comes from p''(s = 1) of the quintic piece, where the positions'
      // rounding (3e-5 m) enters as ~60·3e-5 m / dt² ≈ 2e-11 m/s².
      EXPECT_LT((file.acceleration(sc, t) - kepler.acceleration(sc, t)).norm(), 1e-10);
    }
    // Links come out in the paper's order although the file stores [12, 23, 31, 13, 32, 21].
    // Tolerances: the rounding of the mean anomaly (ulp(4 rad) · 1 AU ≈ 1e-4 m) limits both codes
    // to ~4e-13 s in τ; the reference's τ̇ is a ±20 s central difference of such roots.
    for (Mosa m : all_mosas) {
      EXPECT_NEAR(file.ltt(m, t), kepler.ltt(m, t), 5e-13) << "link " << name(m);
      EXPECT_NEAR(file.ltt_rate(m, t), kepler.ltt_rate(m, t), 5e-14) << "link " << name(m);
    }
  }
  fs::remove(p);
}

TEST(LisaOrbitsFile, RoundTripGivesLttWithin1ns) {
  const KeplerianOrbits kepler;
  const fs::path p = tmp("roundtrip.h5");
  // One year at the LISA Orbits default spacing of 1e5 s.
  write_lisa_orbits_file(kepler, p.string(), TimeGrid{0.0, 1e5, 317});
  const LisaOrbitsFile file(p.string());
  EXPECT_EQ(file.t_begin(), 0.0);
  EXPECT_GE(file.t_end(), constants::sidereal_year);
  double worst_ltt = 0.0, worst_rate = 0.0, worst_x = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double t = constants::sidereal_year * (k + 0.37) / 501.0;  // between the samples
    for (Mosa m : all_mosas) {
      worst_ltt = std::max(worst_ltt, std::abs(file.ltt(m, t) - kepler.ltt(m, t)));
      worst_rate = std::max(worst_rate, std::abs(file.ltt_rate(m, t) - kepler.ltt_rate(m, t)));
    }
    for (int sc = 1; sc <= 3; ++sc)
      worst_x = std::max(worst_x, (file.position(sc, t) - kepler.position(sc, t)).norm());
  }
  std::cout << "round trip at dt = 1e5 s: |dtau| <= " << worst_ltt << " s, |dtau_rate| <= " << worst_rate
            << ", |dx| <= " << worst_x << " m\n";
  EXPECT_LT(worst_ltt, 1e-9);
  EXPECT_LT(worst_rate, 1e-13);
  EXPECT_LT(worst_x, 1.0);
  checks::expect_ltt_asymmetry(file, 0.0, constants::sidereal_year, 13);
  checks::expect_pointing_along_arms(file, 0.42 * constants::sidereal_year);
  checks::expect_frame_rates(file, 0.42 * constants::sidereal_year, 1000.0);
  // The stored column 0 is link 12, column 1 link 23 (file order).
  const io::File raw = io::File::open(p.string());
  const io::Array ltt = raw.read("tcb/ltt", {317, 6});
  EXPECT_EQ(ltt.data[1], kepler.link_series(TimeGrid{0.0, 1.0, 1}).ltt[Mosa::m23][0]);
  EXPECT_EQ(raw.units("tcb/x"), "m");
  fs::remove(p);
}

TEST(LisaOrbitsFile, EpochShiftsTheTimeOrigin) {
  const KeplerianOrbits kepler;
  const fs::path p = tmp("epoch.h5");
  write_lisa_orbits_file(kepler, p.string(), TimeGrid{5e5, 1e5, 20});
  const LisaOrbitsFile relative(p.string()), absolute(p.string(), 0.0);
  EXPECT_EQ(relative.t_begin(), 0.0);
  EXPECT_EQ(absolute.t_begin(), 5e5);
  EXPECT_NEAR(absolute.ltt(Mosa::m31, 1e6), kepler.ltt(Mosa::m31, 1e6), 1e-9);
  EXPECT_EQ(relative.ltt(Mosa::m31, 5e5), absolute.ltt(Mosa::m31, 1e6));
  fs::remove(p);
}

TEST(LisaOrbitsFile, BadInputNamesFileDatasetAndRange) {
  {
    const std::string e = input_error([] { LisaOrbitsFile("/nonexistent/orbits.h5"); });
    EXPECT_NE(e.find("/nonexistent/orbits.h5"), std::string::npos) << e;
  }
  {  // missing dataset
    const fs::path p = small_file("missing.h5");
    io::File::open(p.string(), io::Mode::read_write).remove("tcb/d_ltt");
    const std::string e = input_error([&] { LisaOrbitsFile{p.string()}; });
    EXPECT_NE(e.find("tcb/d_ltt"), std::string::npos) << e;
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    fs::remove(p);
  }
  {  // wrong shape
    const fs::path p = small_file("shape.h5");
    io::File::open(p.string(), io::Mode::read_write).write("tcb/x", std::vector<double>(30), "m");
    const std::string e = input_error([&] { LisaOrbitsFile{p.string()}; });
    EXPECT_NE(e.find("tcb/x"), std::string::npos) << e;
    EXPECT_NE(e.find("(10, 3, 3)"), std::string::npos) << e;
    fs::remove(p);
  }
  {  // missing attribute, old layout
    const fs::path p = small_file("attrs.h5");
    {
      io::File f = io::File::open(p.string(), io::Mode::read_write);
      f.set_attr("/", "version", "1.0.2");
    }
    std::string e = input_error([&] { LisaOrbitsFile{p.string()}; });
    EXPECT_NE(e.find("1.0.2"), std::string::npos) << e;
    fs::remove(p);
  }
  {  // time range not covering the simulation
    const fs::path p = small_file("short.h5");
    const LisaOrbitsFile f(p.string());
    std::string e = input_error([&] { f.require_range(0.0, 1e5); });
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 90000] s"), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 100000] s"), std::string::npos) << e;
    e = input_error([&] { f.ltt(Mosa::m12, 1e5); });
    EXPECT_NE(e.find("t = 100000"), std::string::npos) << e;
    e = input_error([&] { f.link_series(TimeGrid{0.0, 1.0, 100000}); });
    EXPECT_NE(e.find("[0, 99999] s"), std::string::npos) << e;
    fs::remove(p);
  }
}
