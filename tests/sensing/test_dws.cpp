// DWS (paper: Methods: Sensing, Methods: Control): the non-linear Eqs. dws-nonlin-eta/phi against the
// paper's matrix product and its first-order Eqs. dws-approx-*, whose difference scales as ε²; the
// equal-angle forms at φ_b = π/3; and the controller combinations' readout-noise gains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "dynamics/frames.hpp"
#include "sensing/dws.hpp"

namespace {

using namespace ttlsim::sensing;
using ttlsim::dynamics::half_breathing_angle;
using ttlsim::dynamics::PlantState;

// Standard normal variates by Box–Muller on a fixed engine (reproducible, fully specified).
class Gauss {
 public:
  explicit Gauss(std::uint64_t seed) : gen_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(gen_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 gen_;
};

TEST(Dws, PointingDirectionIsThePapersMatrixProduct) {
  // Large angles too: the cancellation-free evaluation equals T_i·e_x from the literal product, and
  // with the MOSA roll θ_i included in T_HB the pointing is unchanged.
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int k = 0; k < 500; ++k) {
    const Vec3 sc(u(gen), u(gen), u(gen));
    const double eta = u(gen), phi = u(gen), theta = u(gen);
    for (std::size_t i = 0; i < 2; ++i) {
      const double half = half_breathing_angle(i, M_PI / 3.0 + 0.1 * u(gen));
      const Vec3 literal = ttlsim::dynamics::pointing_transform(sc, eta, phi, half).col(0);
      EXPECT_LE((pointing_direction(sc, eta, phi, half) - literal).cwiseAbs().maxCoeff(), 1e-15);
      const Mat3 with_roll = ttlsim::dynamics::rot_z(half) * ttlsim::dynamics::T_BO(sc).transpose() *
                             ttlsim::dynamics::T_HB(Vec3(theta, eta, phi), half).transpose();
      EXPECT_LE((with_roll.col(0) - literal).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(Dws, NonlinearMatchesScipysRotations) {
  // Golden values from scipy.spatial.transform (active, quaternion-based; tests/sensing/golden_dws.py):
  // an independent check of the passive convention and of the composition order of T_i.
  // Theta, H, Phi, eta_i, phi_i, phi_b^+-, eta_dws, phi_dws (tests/sensing/golden_dws.py)
  const double golden[][8] = {
      {5.8179901496498854e-07, -9.8555880630853408e-07, -3.6413532421558424e-07, 7.1217644154553932e-07,
       -1.6180761748472048e-07, 0.51466638788205743, -4.3209746090293665e-07, -5.2594265211199781e-07},
      {-0.00056027580094044206, -0.00040880472528361292, 0.00073514023240189125, -0.00058563352207263828,
       -0.00014930843455815456, -0.53330840550434455, -0.0012225443028214445, 0.00058596548925134173},
      {0.02008184684133282, -0.02890734560652879, -0.0090761839599302948, -0.02677813171305965,
       0.030063042975399992, 0.52203471097204035, -0.061921666388654616, 0.021191362133338797},
      {0.095583072989509257, -0.16854005092115718, 0.096150838233064154, 0.16347753376038918,
       0.14121230153808875, -0.51466787672193859, 0.039491388323933438, 0.26064326840161883},
      {5.4324093615488134e-07, -6.1369714248117057e-07, -5.3914185761735897e-07, 8.7809842783103527e-07,
       7.1584434462149414e-07, 0.52489799723625452, 7.4788637531985993e-08, 1.7670273118575069e-07},
      {8.0056488985259084e-05, 0.00065859426031904776, -8.4285021917876799e-05, 0.00095197633648231423,
       -0.00017981295646582397, -0.52213298469049685, 0.0015626977031897248, -0.00026445021896643077},
      {0.036506630999456523, -0.0013133115872362656, 0.021228408293403903, -0.022451487045155417,
       -0.037769205506288074, 0.53180435057653219, -0.040904592105452123, -0.0175160041916263},
      {0.13574273960790451, -0.20226025273559514, -0.098201276205685639, -0.25800013217819756,
       0.27794302051578612, -0.52369147602919464, -0.41682852028985889, 0.12849099228917782},
      {-5.4699489209749202e-07, -8.5261832527918056e-07, 3.6098317129770737e-07, -5.4586285525427764e-08,
       -9.8167853507603732e-07, 0.52113098608421449, -5.21698494942396e-07, -6.2069533786210438e-07},
      {0.00030057086327076911, 0.00054060419216288302, -8.8926309602904927e-05, -0.00074887590561613273,
       0.0004921130319048186, -0.51772592819472529, -0.00013036239555840726, 0.00040310814297688787},
      {0.037353384676796456, -0.024518129110577026, -0.040011681328603166, -0.0055753035899888453,
       -0.022335603221401767, 0.52928451731727955, -0.045142617565622559, -0.06241575811019872},
      {-0.23838015627554635, 0.17864055562307665, -0.054621933844943092, 0.28332006057172404,
       0.21397813264361756, -0.5168316805236971, 0.3721506799066065, 0.08367062502237349},
  };
  for (const auto& g : golden) {
    const DwsAngles d = dws_nonlinear(Vec3(g[0], g[1], g[2]), g[3], g[4], g[5]);
    EXPECT_NEAR(d.eta, g[6], 1e-15) << g[0];
    EXPECT_NEAR(d.phi, g[7], 1e-15) << g[0];
  }
}

TEST(Dws, NonlinearMinusFirstOrderScalesAsEpsilonSquared) {
  // Least-squares log-log slope of |non-linear − first order| over ε = 1e-8 … 1e-4 rad, per channel,
  // for the nominal and for a flexed breathing angle.
  const Vec3 dir_sc(0.8, -1.1, 0.6);
  const double dir_eta[2] = {-0.7, 0.9}, dir_phi[2] = {1.2, -0.5};
  for (double phib : {M_PI / 3.0, 1.0312}) {
    for (std::size_t i = 0; i < 2; ++i) {
      const double half = half_breathing_angle(i, phib);
      std::vector<double> le, ld_eta, ld_phi;
      for (int k = 0; k <= 16; ++k) {
        const double eps = std::pow(10.0, -8.0 + 0.25 * k);
        const DwsAngles nl = dws_nonlinear(eps * dir_sc, eps * dir_eta[i], eps * dir_phi[i], half);
        const DwsAngles fo = dws_first_order(eps * dir_sc, eps * dir_eta[i], eps * dir_phi[i], half);
        le.push_back(std::log10(eps));
        ld_eta.push_back(std::log10(std::abs(nl.eta - fo.eta)));
        ld_phi.push_back(std::log10(std::abs(nl.phi - fo.phi)));
      }
      auto slope = [&](const std::vector<double>& y) {
        double mx = 0, my = 0;
        for (std::size_t k = 0; k < le.size(); ++k) mx += le[k], my += y[k];
        mx /= le.size(), my /= le.size();
        double sxy = 0, sxx = 0;
        for (std::size_t k = 0; k < le.size(); ++k)
          sxy += (le[k] - mx) * (y[k] - my), sxx += (le[k] - mx) * (le[k] - mx);
        return sxy / sxx;
      };
      EXPECT_NEAR(slope(ld_eta), 2.0, 0.05) << "eta, MOSA " << i << ", phi_b " << phib;
      EXPECT_NEAR(slope(ld_phi), 2.0, 0.05) << "phi, MOSA " << i << ", phi_b " << phib;
      std::printf("MOSA %zu, phi_b = %.4f: slopes eta %.4f, phi %.4f\n", i, phib, slope(ld_eta),
                  slope(ld_phi));
    }
  }
}

TEST(Dws, FirstOrderAtSixtyDegreesIsTheEqualAngleForm) {
  // Eqs. (dws-approx-eta1-equal), (dws-approx-eta2-equal).
  const Vec3 sc(1e-7, -2e-7, 3e-7);
  const double eta1 = 4e-8, eta2 = -5e-8;
  const DwsAngles d1 = dws_first_order(sc, eta1, 0.0, half_breathing_angle(0, M_PI / 3.0));
  const DwsAngles d2 = dws_first_order(sc, eta2, 0.0, half_breathing_angle(1, M_PI / 3.0));
  EXPECT_NEAR(d1.eta, eta1 + std::sqrt(3.0) / 2.0 * sc(1) - 0.5 * sc(0), 1e-22);
  EXPECT_NEAR(d2.eta, eta2 + std::sqrt(3.0) / 2.0 * sc(1) + 0.5 * sc(0), 1e-22);
  EXPECT_EQ(d1.phi, sc(2));
}

TEST(Dws, ReadoutUsesTheStateAndTheTimeVaryingBreathingAngle) {
  PlantState x = PlantState::Zero();
  ttlsim::dynamics::sc_alpha(x) = Vec3(2e-8, 3e-8, -1e-8);
  ttlsim::dynamics::mosa_alpha(x, 0) = Vec3(5e-8, 1e-8, 2e-8);
  ttlsim::dynamics::mosa_alpha(x, 1) = Vec3(-5e-8, -3e-8, 4e-8);
  DwsNoise w;
  w.mosa[1].phi = 1e-10;
  for (double phib : {M_PI / 3.0, 1.0648}) {
    const DwsReadout r = dws_readout(x, phib, w);
    for (std::size_t i = 0; i < 2; ++i) {
      const Vec3 m = ttlsim::dynamics::mosa_alpha(x, i);
      const DwsAngles d =
          dws_nonlinear(ttlsim::dynamics::sc_alpha(x), m(1), m(2), half_breathing_angle(i, phib));
      EXPECT_EQ(r.mosa[i].eta, d.eta + w.mosa[i].eta);
      EXPECT_EQ(r.mosa[i].phi, d.phi + w.mosa[i].phi);
    }
  }
  // The breathing angle changes η through H cos φ_b^± − Θ sin φ_b^±.
  EXPECT_NE(dws_readout(x, M_PI / 3.0).mosa[0].eta, dws_readout(x, 1.0648).mosa[0].eta);
}

TEST(Dws, AnalyticRatesMatchTheDerivativeAlongTheCardanRates) {
  // Angles up to 0.3 rad so every non-linear term counts: the rate equals the central difference of
  // the DWS angles moved along α̇ = E(α)⁻¹ω (spacecraft and MOSA), to the difference's O(h²) error.
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 200; ++k) {
    PlantState x = PlantState::Zero();
    for (int j : {0, 1, 2, 12, 13, 14, 18, 19, 20}) x(j) = u(gen);
    for (int j : {3, 4, 5, 15, 16, 17, 21, 22, 23}) x(j) = 1e-3 * u(gen);
    const double phib = M_PI / 3.0 + 0.1 * u(gen);
    const double h = 1e-3;
    auto moved = [&](double s) {
      PlantState y = x;
      ttlsim::dynamics::sc_alpha(y) +=
          s * ttlsim::dynamics::cardan_rates(Vec3(ttlsim::dynamics::sc_alpha(x)),
                                             Vec3(ttlsim::dynamics::sc_omega(x)));
      for (std::size_t i = 0; i < 2; ++i)
        ttlsim::dynamics::mosa_alpha(y, i) +=
            s * ttlsim::dynamics::cardan_rates(Vec3(ttlsim::dynamics::mosa_alpha(x, i)),
                                               Vec3(ttlsim::dynamics::mosa_omega(x, i)));
      return dws_readout(y, phib);
    };
    const DwsReadout plus = moved(h), minus = moved(-h);
    for (std::size_t i = 0; i < 2; ++i) {
      const DwsAngles r = dws_rates(x, i, phib);
      const double fd_eta = (plus.mosa[i].eta - minus.mosa[i].eta) / (2 * h);
      const double fd_phi = (plus.mosa[i].phi - minus.mosa[i].phi) / (2 * h);
      EXPECT_NEAR(r.eta, fd_eta, 1e-8 * 1e-3) << k;
      EXPECT_NEAR(r.phi, fd_phi, 1e-8 * 1e-3) << k;
    }
  }
}

TEST(Dws, ControllerCombinationsRecoverTheSpacecraftAnglesAtFirstOrder) {
  // Eqs. (dws-control-sc-angles1–3) at φ_b = π/3, noise-free: Θ + η_2 − η_1, H + (η_1 + η_2)/√3,
  // Φ + (φ_1 + φ_2)/2 and φ_1 − φ_2, to second order in the ~1e-8 rad angles.
  PlantState x = PlantState::Zero();
  const Vec3 sc(2e-8, 3e-8, -1e-8);
  ttlsim::dynamics::sc_alpha(x) = sc;
  ttlsim::dynamics::mosa_alpha(x, 0) = Vec3(0.0, 1e-8, 2e-8);
  ttlsim::dynamics::mosa_alpha(x, 1) = Vec3(0.0, -3e-8, 4e-8);
  const DwsControlInputs c = controller_combinations(dws_readout(x, M_PI / 3.0));
  const double second_order = 1e-14;  // ~ (Σ|angles|)² for angles of a few 1e-8 rad
  EXPECT_NEAR(c.theta, sc(0) + (-3e-8 - 1e-8), second_order);
  EXPECT_NEAR(c.eta, sc(1) + (1e-8 - 3e-8) / std::sqrt(3.0), second_order);
  EXPECT_NEAR(c.phi, sc(2) + 0.5 * (2e-8 + 4e-8), second_order);
  EXPECT_NEAR(c.phi_diff, 2e-8 - 4e-8, second_order);
}

TEST(Dws, ReadoutNoiseGainsOfTheControllerCombinations) {
  // Independent white readout noises of equal ASD: variance ratios 2, 2/3, 1/2 (ASD gains √2,
  // √(2/3), 1/√2 for Θ, H, Φ; the paper's "2, 1.15, 1" are the coefficient sums) and 2 for φ_1 − φ_2.
  const double sigma = white_sigma(0.2e-9, 16.0);
  EXPECT_NEAR(sigma, 0.2e-9 * std::sqrt(8.0), 1e-24);
  Gauss g(20261213);
  const PlantState still = PlantState::Zero();
  const long n = 400000;
  double s_in = 0, s_theta = 0, s_eta = 0, s_phi = 0, s_diff = 0;
  for (long k = 0; k < n; ++k) {
    DwsNoise w;
    for (auto& m : w.mosa) m = {sigma * g(), sigma * g()};
    s_in += w.mosa[0].eta * w.mosa[0].eta + w.mosa[1].phi * w.mosa[1].phi;
    const DwsControlInputs c = controller_combinations(dws_readout(still, M_PI / 3.0, w));
    s_theta += c.theta * c.theta, s_eta += c.eta * c.eta, s_phi += c.phi * c.phi,
        s_diff += c.phi_diff * c.phi_diff;
  }
  const double var = s_in / (2.0 * n);
  // Relative standard error of a variance from n samples: √(2/n) ≈ 0.22 %; allow 1 %.
  EXPECT_NEAR(std::sqrt(s_theta / n / var), std::sqrt(2.0), 0.01 * std::sqrt(2.0));
  EXPECT_NEAR(std::sqrt(s_eta / n / var), std::sqrt(2.0 / 3.0), 0.01 * std::sqrt(2.0 / 3.0));
  EXPECT_NEAR(std::sqrt(s_phi / n / var), std::sqrt(0.5), 0.01 * std::sqrt(0.5));
  EXPECT_NEAR(std::sqrt(s_diff / n / var), std::sqrt(2.0), 0.01 * std::sqrt(2.0));
  std::printf("ASD gains: Theta %.4f, H %.4f, Phi %.4f, phi1-phi2 %.4f\n", std::sqrt(s_theta / n / var),
              std::sqrt(s_eta / n / var), std::sqrt(s_phi / n / var), std::sqrt(s_diff / n / var));
}

}  // namespace
