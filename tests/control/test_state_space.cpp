// State-space machinery against independent results: analytic transfer functions, time-domain
// convolution, the composition rules, and the scipy frequency responses of the designed
// controllers (golden file written by scripts/design/design_dfacs.py from transfer-function factors).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "control/dfacs_config.hpp"
#include "control/state_space.hpp"
#include "support/shared_data.hpp"

using namespace ttlsim::control;
using cd = std::complex<double>;

namespace {
// First-order section y[k] = a y[k-1] + b u[k-1] + d u[k]: H(z) = d + b/(z − a).
StateSpace first_order(double a, double b, double d) {
  return StateSpace(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                    Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Constant(1, 1, d));
}
}  // namespace

TEST(StateSpace, StepMatchesDifferenceEquation) {
  // H(z) = d + b/(z − a)  ⇔  y[k] = a y[k-1] + d u[k] + (b − a d) u[k-1]
  const double a = 0.9, b = 0.5, d = 0.25;
  StateSpace s = first_order(a, b, d);
  double y_prev = 0.0, u_prev = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double u = std::sin(0.3 * k) + (k == 0 ? 1.0 : 0.0);
    const double y = s.step(Eigen::VectorXd::Constant(1, u))(0);
    EXPECT_NEAR(y, a * y_prev + d * u + (b - a * d) * u_prev, 1e-14);
    y_prev = y;
    u_prev = u;
  }
}

TEST(StateSpace, ResponseIsAnalyticTransferFunction) {
  const StateSpace s = first_order(0.9, 0.5, 0.25);
  for (double f : {1e-4, 0.1, 1.0, 7.9}) {
    const cd z = std::polar(1.0, 2 * M_PI * f / 16.0);
    EXPECT_LT(std::abs(s.frequency_response(f, 16.0)(0, 0) - (0.25 + 0.5 / (z - 0.9))), 1e-14);
  }
  const StateSpace d = StateSpace::delay(2);
  const cd z = std::polar(1.0, 0.7);
  EXPECT_LT(std::abs(d.response(z)(1, 1) - 1.0 / z), 1e-15);
  EXPECT_EQ(d.response(z)(0, 1), cd(0.0));
}

TEST(StateSpace, SteadyStateSinusoidMatchesFrequencyResponse) {
  // Time-domain check of step(): after the transient, a sinusoid comes out scaled by |H|, shifted by arg H.
  const StateSpace h = series(first_order(0.95, 0.1, 0.0), first_order(-0.3, 1.0, 2.0));
  StateSpace s = h;
  const double w = 0.2;
  const cd H = h.response(std::polar(1.0, w))(0, 0);
  double max_err = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double y = s.step(Eigen::VectorXd::Constant(1, std::cos(w * k)))(0);
    if (k > 1500) max_err = std::max(max_err, std::abs(y - std::abs(H) * std::cos(w * k + std::arg(H))));
  }
  EXPECT_LT(max_err, 1e-10);
}

TEST(StateSpace, CompositionRules) {
  const StateSpace a = first_order(0.5, 1.0, 0.1), b = first_order(-0.2, 0.3, 1.0);
  const cd z = std::polar(1.0, 0.4);
  const cd ha = a.response(z)(0, 0), hb = b.response(z)(0, 0);
  EXPECT_LT(std::abs(series(a, b).response(z)(0, 0) - ha * hb), 1e-14);
  EXPECT_LT(std::abs(parallel(a, b).response(z)(0, 0) - (ha + hb)), 1e-14);
  const Eigen::MatrixXcd H = append(a, b).response(z);
  EXPECT_LT(std::abs(H(0, 0) - ha), 1e-14);
  EXPECT_LT(std::abs(H(1, 1) - hb), 1e-14);
  EXPECT_EQ(H(0, 1), cd(0.0));
  const StateSpace g = StateSpace::gain(Eigen::MatrixXd::Constant(1, 1, 3.0));
  EXPECT_LT(std::abs(series(a, g).response(z)(0, 0) - 3.0 * ha), 1e-14);
}

TEST(StateSpace, RejectsInconsistentShapes) {
  EXPECT_THROW(StateSpace(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1),
                          Eigen::MatrixXd::Zero(1, 2), Eigen::MatrixXd::Zero(1, 1)),
               std::invalid_argument);
}

TEST(StateSpace, DesignedControllersMatchScipyTransferFunctions) {
  // Golden: product of Tustin-discretised factors evaluated by scipy (independent of the state-space
  // realisation stored in params/lisa.toml, which this test reads).
  const auto src = ttlsim::testing::source_dir();
  const DfacsConfig cfg = load_dfacs(src / "params/lisa.toml");
  std::ifstream in(src / "tests/golden/control/dfacs_freqresp.csv");
  ASSERT_TRUE(in) << "golden file missing";
  std::map<std::string, LoopId> ids = {{"attitude", LoopId::attitude},
                                       {"mosa", LoopId::mosa},
                                       {"drag_free", LoopId::drag_free},
                                       {"suspension", LoopId::suspension}};
  std::string line;
  int n = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("loop,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string name, f, re, im;
    std::getline(ss, name, ',');
    std::getline(ss, f, ',');
    std::getline(ss, re, ',');
    std::getline(ss, im, ',');
    const cd want(std::stod(re), std::stod(im));
    const LoopConfig& l = cfg.loop(ids.at(name));
    const Eigen::MatrixXcd H = l.controller.frequency_response(std::stod(f), cfg.fs);
    for (Eigen::Index ax = 0; ax < H.rows(); ++ax) {  // every axis of the block-diagonal controller
      const double rel = std::abs(H(ax, ax) - want) / std::abs(want);
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-9) << name << " axis " << ax << " f = " << f;
      for (Eigen::Index o = 0; o < H.cols(); ++o) {
        if (o == ax) continue;
        EXPECT_EQ(H(ax, o), cd(0.0));
      }
    }
    ++n;
  }
  EXPECT_EQ(n, 4 * 41);
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("worst relative deviation from scipy: %.3g\n", worst);
}
