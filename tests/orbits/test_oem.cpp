// ESA trailing orbits from the CCSDS OEM files (paper App. A and App. G).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "orbit_checks.hpp"
#include "orbits/oem_orbits.hpp"
#include "support/input_error.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;
namespace fs = std::filesystem;

namespace {
const char* folder = "data/orbits/esa-crema-2p0-trailing";

std::array<std::string, 3> oem_paths(const fs::path& dir) {
  std::array<std::string, 3> p;
  for (int k = 1; k <= 3; ++k)
    p[static_cast<std::size_t>(k - 1)] =
        (dir / ("trajectory_out_mida-20deg_cw_sg-2nmss_may_launch_lisa" + std::to_string(k) + ".oem"))
            .string();
  return p;
}

using ttlsim::testing::input_error;
}  // namespace

TEST(OemEpoch, CalendarArithmetic) {
  EXPECT_EQ(seconds_between("2036-12-09T00:00:29.327664", "2036-12-09T00:00:29.327664"), 0.0);
  EXPECT_NEAR(seconds_between("2036-12-09T00:00:29.327664", "2036-12-11T19:25:14.265769"),
              2 * 86400 + 19 * 3600 + 25 * 60 + 14.265769 - 29.327664, 1e-7);
  // 2036 is a leap year: Feb 29 exists; day-of-year form.
  EXPECT_EQ(seconds_between("2036-02-28T00:00:00", "2036-03-01T00:00:00"), 2 * 86400.0);
  EXPECT_EQ(seconds_between("2036-001T00:00:00", "2036-060T12:00:00"), 59.5 * 86400);
  EXPECT_EQ(seconds_between("2036-12-31T00:00:00", "2037-01-01T00:00:00Z"), 86400.0);
  EXPECT_THROW(seconds_between("2036-12-09", "2036-12-09T00:00:00"), InputError);
  EXPECT_THROW(seconds_between("2036-13-09T00:00:00", "2036-12-09T00:00:00"), InputError);
}

TEST(Oem, HeaderUnitsAndEpochs) {
  TTLSIM_REQUIRE_SHARED(dir, folder);
  const auto paths = oem_paths(dir);
  const OemEphemeris e = read_oem(paths[0]);
  EXPECT_EQ(e.time_system, "TCB");
  EXPECT_EQ(e.center_name, "SUN");
  EXPECT_EQ(e.ref_frame, "EME2000");
  EXPECT_EQ(e.interpolation, "HERMITE");
  EXPECT_EQ(e.interpolation_degree, 7);
  ASSERT_GT(e.t.size(), 1000u);
  EXPECT_EQ(e.t.size(), e.a.size());
  // The first sample is the paper's t0 (App. A) exactly; the second 2 d 19 h 24 min later.
  EXPECT_EQ(e.t[0], 0.0);
  EXPECT_NEAR(e.t[1], 2 * 86400 + 19 * 3600 + 24 * 60 + 44.938105, 1e-6);
  // km → m: heliocentric distance ≈ 1 AU, speed ≈ 30 km/s, |a| ≈ GM/r².
  const double r = e.x[0].norm();
  EXPECT_NEAR(r / constants::au, 1.0, 0.03);
  EXPECT_NEAR(e.v[0].norm(), 2.98e4, 1.5e3);
  EXPECT_NEAR(e.a[0].norm(), constants::gm_sun / (r * r), 0.01 * constants::gm_sun / (r * r));
  EXPECT_NEAR(e.x[0].x(), 80831155.766481e3, 1e-3);
}

TEST(Oem, InterpolationReproducesHeldOutSamples) {
  TTLSIM_REQUIRE_SHARED(dir, folder);
  const auto paths = oem_paths(dir);
  std::array<OemEphemeris, 3> full, even;
  for (std::size_t k = 0; k < 3; ++k) {
    full[k] = read_oem(paths[k]);
    even[k] = full[k];
    even[k].t.clear();
    even[k].x.clear();
    even[k].v.clear();
    even[k].a.clear();
    for (std::size_t q = 0; q < full[k].t.size(); q += 2) {
      even[k].t.push_back(full[k].t[q]);
      even[k].x.push_back(full[k].x[q]);
      even[k].v.push_back(full[k].v[q]);
      even[k].a.push_back(full[k].a[q]);
    }
  }
  OemOptions file_frame;
  file_frame.frame = OemFrame::file;
  const OemOrbits half(even, file_frame), all(full, file_frame);
  double worst_x = 0.0, worst_v = 0.0, worst_v_all = 0.0, worst_a_all = 0.0;
  for (int sc = 1; sc <= 3; ++sc) {
    const OemEphemeris& e = full[static_cast<std::size_t>(sc - 1)];
    for (std::size_t q = 1; q + 1 < e.t.size(); q += 2) {
      if (e.t[q] > half.t_end()) break;
      worst_x = std::max(worst_x, (half.position(sc, e.t[q]) - e.x[q]).norm());
      worst_v = std::max(worst_v, (half.velocity(sc, e.t[q]) - e.v[q]).norm());
    }
    // With every sample: velocity and acceleration (derivatives of the position interpolant)
    // against the file's own columns. They agree to the level set by the trajectory itself, not
    // by rounding (1e-4 m/s, 1e-9 m/s²): degree-7 Hermite through the file's x and v leaves the
    // same ~200 m held-out residuals (checked with scipy's KroghInterpolator), a sign of small
    // acceleration steps between the files' ~13-day arcs (the name says "sg-2nmss"). Unit or
    // time-origin errors would show up as factors of 1000 or as km/s.
    for (std::size_t q = 0; q < e.t.size(); ++q) {
      worst_v_all = std::max(worst_v_all, (all.velocity(sc, e.t[q]) - e.v[q]).norm());
      worst_a_all = std::max(worst_a_all, (all.acceleration(sc, e.t[q]) - e.a[q]).norm());
    }
  }
  std::cout << "held-out samples (every other one dropped): |dx| <= " << worst_x << " m, |dv| <= " << worst_v
            << " m/s; all samples: |v - v_file| <= " << worst_v_all << " m/s, |a - a_file| <= " << worst_a_all
            << " m/s^2\n";
  EXPECT_LT(worst_x, 1e3);
  EXPECT_LT(worst_v, 1e-2);
  EXPECT_LT(worst_v_all, 1e-2);
  EXPECT_LT(worst_a_all, 2e-7);
}

TEST(Oem, ArmsAnglesAndLttOverTheFirstYear) {
  TTLSIM_REQUIRE_SHARED(dir, folder);
  const OemOrbits o = OemOrbits::from_files(oem_paths(dir));
  EXPECT_EQ(o.t_begin(), 0.0);
  const auto r = checks::measure(o, 0.0, constants::sidereal_year, 731, "esa-trailing");
  EXPECT_GT(r.arm.lo, 2.5e9 * (1 - 0.02));
  EXPECT_LT(r.arm.hi, 2.5e9 * (1 + 0.02));
  EXPECT_GT(r.angle_deg.lo, 60.0 - 1.5);
  EXPECT_LT(r.angle_deg.hi, 60.0 + 1.5);
  // The paper's t0 = 0 s itself is usable: τ(0) needs positions ~8 s before the first sample.
  EXPECT_NEAR(o.ltt(Mosa::m12, 0.0), 8.3, 0.2);
}

TEST(Oem, AsymmetryPointingAndFrameRates) {
  TTLSIM_REQUIRE_SHARED(dir, folder);
  const OemOrbits o = OemOrbits::from_files(oem_paths(dir));
  checks::expect_ltt_asymmetry(o, 0.0, constants::sidereal_year, 25);
  for (double t : {1e5, 0.3 * constants::sidereal_year, 0.71 * constants::sidereal_year}) {
    checks::expect_pointing_along_arms(o, t);
    checks::expect_frame_rates(o, t, 1000.0);
    const double Omega = 2 * constants::pi / constants::sidereal_year;
    for (int i = 1; i <= 3; ++i) EXPECT_NEAR(o.omega_OJ(i, t).norm(), Omega, 0.05 * Omega);
  }
  // τ̇ (analytic, from the interpolant's velocities) against the derivative of τ.
  for (double t : {2e5, 0.5 * constants::sidereal_year})
    for (Mosa m : all_mosas) {
      const double h = 50.0;
      EXPECT_NEAR(o.ltt_rate(m, t), (o.ltt(m, t + h) - o.ltt(m, t - h)) / (2 * h), 1e-12)
          << "link " << name(m);
    }
  // The frame choice rotates vectors only: scalars agree.
  OemOptions eme;
  eme.frame = OemFrame::file;
  const OemOrbits f = OemOrbits::from_files(oem_paths(dir), eme);
  EXPECT_NEAR(f.ltt(Mosa::m32, 1e6), o.ltt(Mosa::m32, 1e6), 1e-14);
  EXPECT_NEAR(f.breathing_angle(3, 1e6), o.breathing_angle(3, 1e6), 1e-13);
  // Ecliptic axes: the constellation's normal is ~60° from the ecliptic pole (Keplerian-like).
  const Vec3 normal = o.frame_O(1, 1e6).row(2).transpose();
  EXPECT_NEAR(std::acos(std::abs(normal.z())) * 180 / constants::pi, 60.0, 1.0);
}

TEST(Oem, BadInput) {
  TTLSIM_REQUIRE_SHARED(dir, folder);
  const auto paths = oem_paths(dir);
  std::string e = input_error([] { read_oem("/nonexistent/sc1.oem"); });
  EXPECT_NE(e.find("/nonexistent/sc1.oem"), std::string::npos) << e;
  // A time system other than TCB is refused (no silent time-scale conversion).
  std::ifstream in(paths[1]);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const auto ts = text.find("TCB", text.find("TIME_SYSTEM"));
  text.replace(ts, 3, "UTC");
  const fs::path utc = fs::temp_directory_path() / ("ttlsim_oem_utc_" + std::to_string(::getpid()) + ".oem");
  std::ofstream(utc) << text;
  e = input_error([&] { OemOrbits::from_files({paths[0], utc.string(), paths[2]}); });
  EXPECT_NE(e.find("TIME_SYSTEM"), std::string::npos) << e;
  EXPECT_NE(e.find(utc.string()), std::string::npos) << e;
  // A malformed number names the line.
  text = buf.str();
  const auto data = text.find("\n2", text.find("META_STOP")) + 1;  // first data line
  const auto number = text.find_first_not_of(' ', text.find(' ', data));
  text.insert(number + 3, "x");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(data), '\n');
  std::ofstream(utc) << text;
  e = input_error([&] { read_oem(utc.string()); });
  EXPECT_NE(e.find("line " + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("is not a number"), std::string::npos) << e;
  fs::remove(utc);
  // Range: the files end in 2047; a request beyond that names both ranges.
  const OemOrbits o = OemOrbits::from_files(paths);
  e = input_error([&] { o.require_range(0.0, 4e8); });
  EXPECT_NE(e.find("[0, "), std::string::npos) << e;
  EXPECT_NE(e.find("400000000] s"), std::string::npos) << e;
  EXPECT_THROW(o.position(1, -1.0), InputError);
}
