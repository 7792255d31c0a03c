// The constellation of three closed loops: orbit sampling accuracy, the ADC
// output grid, seed determinism and block-split independence, per-spacecraft noise streams, the
// DWS rate definitions, and noise-free settling of all three spacecraft on Keplerian orbits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closedloop/constellation.hpp"
#include "control/dfacs_config.hpp"
#include "core/error.hpp"
#include "dsp/welch.hpp"
#include "instrument/beatnote_simulator.hpp"
#include "lisa_constellation.hpp"
#include "orbits/keplerian_orbits.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim;
using closedloop::ConstellationConfig;
using closedloop::SimProducts;

namespace {

ConstellationConfig config(std::uint64_t seed) { return ttlsim::testing::lisa_constellation({seed, 7}); }

TimeGrid grid(double duration) {
  return TimeGrid::from_rate(0.0, 16.0, static_cast<std::size_t>(duration * 16.0));
}

bool identical(const SimProducts& a, const SimProducts& b) {
  if (a.series.size() != b.series.size()) return false;
  for (std::size_t c = 0; c < a.series.size(); ++c)
    if (a.series[c].name != b.series[c].name || a.series[c].data != b.series[c].data) return false;
  return true;
}

double max_abs(const std::vector<double>& x, std::size_t from = 0) {
  double m = 0.0;
  for (std::size_t k = from; k < x.size(); ++k) m = std::max(m, std::abs(x[k]));
  return m;
}

}  // namespace

// Cubic interpolation of the orbital quantities on 600 s nodes against direct evaluation at the
// midpoints of the nodes over 30 days of Keplerian orbits (they vary on the orbital period).
TEST(OrbitSampler, InterpolationErrorOnKeplerianOrbits) {
  const orbits::KeplerianOrbits o;
  const double t1 = 30 * 86400.0;
  double e_phi = 0.0, e_t = 0.0, e_w = 0.0, e_wd = 0.0, w_max = 0.0, wd_max = 0.0;
  for (int sc = 1; sc <= 3; ++sc) {
    const closedloop::OrbitSampler s(o, sc, 0.0, t1, 600.0);
    EXPECT_LE(s.step(), 600.0);
    for (double t = 0.5 * s.step(); t < t1; t += 7.37 * s.step()) {
      const auto a = s.at(t);
      const auto b = closedloop::OrbitSampler::exact(o, sc, t);
      e_phi = std::max(e_phi, std::abs(a.breathing_angle - b.breathing_angle));
      e_t = std::max(e_t, (a.T_OJ - b.T_OJ).cwiseAbs().maxCoeff());
      e_w = std::max(e_w, (a.omega_OJ - b.omega_OJ).norm());
      e_wd = std::max(e_wd, (a.omega_dot_OJ - b.omega_dot_OJ).norm());
      w_max = std::max(w_max, b.omega_OJ.norm());
      wd_max = std::max(wd_max, b.omega_dot_OJ.norm());
    }
    // Nodes are reproduced exactly.
    const auto n0 = s.at(0.0), e0 = closedloop::OrbitSampler::exact(o, sc, 0.0);
    EXPECT_EQ(n0.breathing_angle, e0.breathing_angle);
  }
  std::printf(
      "max interpolation error: phi_b %.2e rad, T_OJ %.2e, omega %.2e rad/s (|omega| %.2e), "
      "omega_dot %.2e rad/s^2 (|omega_dot| %.2e)\n",
      e_phi, e_t, e_w, w_max, e_wd, wd_max);
  // Relative errors far below anything the loop or the DWS resolves (jitter ~1e-9 rad).
  EXPECT_LT(e_phi, 1e-13);
  EXPECT_LT(e_t, 1e-13);
  EXPECT_LT(e_w, 1e-10 * w_max);
  EXPECT_LT(e_wd, 1e-6 * wd_max);
}

TEST(OrbitSampler, RejectsTimesOutsideItsRange) {
  const orbits::KeplerianOrbits o;
  const closedloop::OrbitSampler s(o, 1, 0.0, 1000.0);
  EXPECT_THROW(s.at(1000.5), InputError);
  EXPECT_THROW(s.at(-1.0), InputError);
}

// Output grid and ADC delay as the instrument's; same seed → bit-identical, independent of the block
// size; another seed → different; the noise streams of one spacecraft do not depend on the others.
TEST(Constellation, SeedDeterminismAndStreaming) {
  const orbits::KeplerianOrbits o;
  const TimeGrid g = grid(300.0);
  ConstellationConfig c = config(11);
  const SimProducts a = closedloop::simulate_constellation(o, g, c);
  EXPECT_EQ(a.series.size(), 3 * closedloop::n_channels_per_sc);
  EXPECT_DOUBLE_EQ(a.grid.dt, 0.25);
  // 145 taps: ⌈144/4⌉ = 36 outputs dropped, 9 s; group delay 72 samples = 4.5 s.
  EXPECT_DOUBLE_EQ(a.grid.t0, 9.0);
  EXPECT_EQ(a.grid.size, 300 * 4 - 36);
  EXPECT_DOUBLE_EQ(a.adc_delay, 4.5);
  for (const auto& s : a.series) EXPECT_EQ(s.data.size(), a.grid.size) << s.name;

  c.block = 1000;  // a block split that is not a multiple of 4096
  const SimProducts b = closedloop::simulate_constellation(o, g, c);
  EXPECT_TRUE(identical(a, b));

  const SimProducts d = closedloop::simulate_constellation(o, g, config(12));
  for (const char* n : {"states/sc1/theta", "states/sc3/phi", "dws_eta/21", "states/mosa32/phi"})
    EXPECT_NE(a[n], d[n]) << n;

  // Turning the noise off leaves zero jitter: every output of a noise-free run on target is zero
  // up to the orbital-frame forcing (≪ the noisy run).
  ConstellationConfig q = config(11);
  q.noise = false;
  const SimProducts z = closedloop::simulate_constellation(o, g, q);
  EXPECT_LT(max_abs(z["dws_phi/12"]), 1e-6 * max_abs(a["dws_phi/12"]));
}

// A channel selection keeps exactly the named series, in the full set's order, with the full set's
// numbers (only the ADC and the storage of the others are skipped); an unknown name is an input error.
TEST(Constellation, ChannelSelectionKeepsTheSameNumbers) {
  const orbits::KeplerianOrbits o;
  const TimeGrid g = grid(200.0);
  ConstellationConfig c = config(4);
  c.pi3_ttl_rates = true;
  const SimProducts all = closedloop::simulate_constellation(o, g, c);
  c.channels = {"mosa_phi_rate_pi3/31", "tm_velocity/23", "states/sc2/eta_rate", "dws_eta_rate/12"};
  const SimProducts some = closedloop::simulate_constellation(o, g, c);
  ASSERT_EQ(some.series.size(), 4u);
  const char* order[] = {"dws_eta_rate/12", "states/sc2/eta_rate", "tm_velocity/23", "mosa_phi_rate_pi3/31"};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(some.series[k].name, order[k]);
    EXPECT_EQ(some.series[k].data, all[order[k]]) << order[k];
  }
  EXPECT_EQ(some.grid.t0, all.grid.t0);
  EXPECT_EQ(some.grid.size, all.grid.size);
  c.channels = {"dws_eta_rate/12", "dws_eta_rate/14"};
  EXPECT_THROW(closedloop::simulate_constellation(o, g, c), InputError);
}

// The spacecraft are independent: perturbing spacecraft 1's initial state changes only its own
// series; spacecraft 2 and 3 stay bit-identical (their noise streams and loops do not see sc1).
TEST(Constellation, SpacecraftAreIndependent) {
  const orbits::KeplerianOrbits o;
  const TimeGrid g = grid(150.0);
  const SimProducts a = closedloop::simulate_constellation(o, g, config(3));
  ConstellationConfig c = config(3);
  dynamics::sc_alpha(c.initial.sc(1)).setConstant(1e-7);
  const SimProducts b = closedloop::simulate_constellation(o, g, c);
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    const std::string& n = a.series[k].name;
    const bool of_sc1 = n.find("sc1/") != std::string::npos || n.find("/12") != std::string::npos ||
                        n.find("/13") != std::string::npos || n.find("mosa12") != std::string::npos ||
                        n.find("mosa13") != std::string::npos;
    if (of_sc1)
      EXPECT_NE(a.series[k].data, b.series[k].data) << n;
    else
      EXPECT_EQ(a.series[k].data, b.series[k].data) << n;
  }
}

// The DWS outputs at zero readout noise equal the noise-free total MOSA angles; with noise, the
// rate channel carries the 5-point derivative of the same white samples as the angle channel.
TEST(Constellation, DwsRateIsTheDerivativeOfTheAngle) {
  const orbits::KeplerianOrbits o;
  const TimeGrid g = grid(200.0);
  ConstellationConfig c = config(5);
  c.params.sensing.dws_eta = c.params.sensing.dws_phi = 0.0;
  const SimProducts z = closedloop::simulate_constellation(o, g, c);
  for (Mosa m : all_mosas) {
    const std::string n(name(m));
    EXPECT_EQ(z["dws_phi/" + n], z["mosa_phi/" + n]) << n;
    EXPECT_EQ(z["dws_eta_rate/" + n], z["mosa_eta_rate/" + n]) << n;
  }
  // With noise: the rate channel is the derivative of the angle channel, bin by bin of the same
  // realisation: PSD(rate) = (2πf)²·PSD(angle) in 0.2–1 Hz (readout-dominated, inside the ADC pass
  // band; 256 s segments keep the window's leakage across the f² slope below 1%).
  const SimProducts a = closedloop::simulate_constellation(o, grid(1100.0), config(5));
  dsp::WelchOptions opt;
  opt.nperseg = 1024;
  for (const char* m : {"12", "31"})
    for (const char* ax : {"eta", "phi"}) {
      const dsp::Spectrum sa = dsp::welch(a[std::string("dws_") + ax + "/" + m], 4.0, opt);
      const dsp::Spectrum sr = dsp::welch(a[std::string("dws_") + ax + "_rate/" + m], 4.0, opt);
      double worst = 0.0;
      for (std::size_t k = 0; k < sa.f.size(); ++k)
        if (sa.f[k] >= 0.2 && sa.f[k] <= 1.0) {
          const double r = std::sqrt(sr.psd[k] / sa.psd[k]) / (2.0 * M_PI * sa.f[k]);
          worst = std::max(worst, std::abs(r - 1.0));
        }
      std::printf("dws_%s/%s: max |ASD(rate)/(2πf ASD(angle)) − 1| over 0.2–1 Hz = %.2e\n", ax, m, worst);
      EXPECT_LT(worst, 0.02) << ax << " " << m;
    }
}

// Noise-free, Keplerian orbits (rotating O frames, breathing angles), all three spacecraft.
SimProducts settle(bool mosa_mode) {
  const orbits::KeplerianOrbits o;
  ConstellationConfig c = config(1);
  c.noise = false;
  for (auto& x : c.initial) {
    dynamics::sc_alpha(x).setConstant(1e-6);
    if (mosa_mode) {
      dynamics::mosa_alpha(x, 0)(2) = 1e-6;
      dynamics::mosa_alpha(x, 1)(2) = -1e-6;
    }
  }
  return closedloop::simulate_constellation(o, grid(2600.0), c);
}

std::size_t index_at(const SimProducts& p, double t) {
  return static_cast<std::size_t>((t - p.grid.t0) / p.grid.dt);
}

// 1 µrad in Θ, H, Φ of every spacecraft: every angle (spacecraft, both MOSAs, all DWS) below
// 1e-12 rad after 2000 s.
TEST(Constellation, NoiseFreeSettlingFromSpacecraftPerturbation) {
  const SimProducts p = settle(false);
  double worst = 0.0;
  for (const auto& s : p.series)
    if (s.units == "rad") {
      const double m = max_abs(s.data, index_at(p, 2000.0));
      EXPECT_LT(m, 1e-12) << s.name;
      worst = std::max(worst, m);
    }
  EXPECT_GT(std::abs(p["states/sc2/theta"].front()), 1e-8);  // the perturbation is seen
  std::printf("spacecraft perturbation: every angle after 2000 s <= %.2e rad\n", worst);
}

// Plus the MOSA opening mode φ1 = +1, φ2 = −1 µrad: MOSA φ, spacecraft Φ and every DWS output
// settle below 1e-12 rad. MOSA θ_i, η_i are not actuated and the current plant has no hinge
// stiffness: the rotating-frame term of Eq. (eom-mosa-attitude) gives the φ transient's angular
// momentum a θ/η component, a constant rate ~|Δφ|·|ω_O/J| that nothing damps, and spacecraft Θ, H
// follow η_i through Θ^dws, H^dws (the pointing stays null). Checked: a steady drift (constant rate)
// of at most 2·|Δφ|·|ω_O/J| (docs/physics-model/closedloop.md).
TEST(Constellation, NoiseFreeSettlingWithMosaOpeningMode) {
  const SimProducts p = settle(true);
  const double omega = 2.0 * M_PI / 3.15581e7;  // |ω_O/J| to 1%: the yearly rotation of O
  const double bound = 2.0 * 1e-6 * omega;
  double worst = 0.0, worst_rate = 0.0;
  for (const auto& s : p.series) {
    if (s.units != "rad") continue;
    // Spacecraft and MOSA θ, η states drift; φ states and every DWS output settle.
    const bool drifting = s.name.find("states/") == 0 && s.name.find("/phi") == std::string::npos;
    if (!drifting) {
      const double m = max_abs(s.data, index_at(p, 2000.0));
      EXPECT_LT(m, 1e-12) << s.name;
      worst = std::max(worst, m);
      continue;
    }
    // Constant rate: slopes over 1000–1500 s and 2000–2500 s agree to 2%, and stay below the bound.
    const auto slope = [&](double t0, double t1) {
      return (s.data[index_at(p, t1)] - s.data[index_at(p, t0)]) / (t1 - t0);
    };
    const double r1 = slope(1000.0, 1500.0), r2 = slope(2000.0, 2500.0);
    EXPECT_LE(std::abs(r2), bound) << s.name;
    if (std::abs(r2) > 1e-16) {
      EXPECT_NEAR(r1 / r2, 1.0, 0.02) << s.name;
    }
    worst_rate = std::max(worst_rate, std::abs(r2));
  }
  std::printf(
      "MOSA opening mode: actuated angles and DWS after 2000 s <= %.2e rad; free-axis drift <= %.2e rad/s "
      "(bound %.2e)\n",
      worst, worst_rate, bound);
}
