// Checks on the real closed loop (short runs, Keplerian orbits): seed determinism, reuse
// (S_0 + A_true·C after TDI) against a run that bakes C into the beatnotes through the instrument's
// TTL slots, and the TTL subtraction with the true coefficients restoring the no-TTL readout.
#include <gtest/gtest.h>

#include <cmath>

#include "inference/filtering.hpp"
#include "inference/regressors.hpp"
#include "pipeline/analyse.hpp"
#include "pipeline/inputs.hpp"
#include "pipeline/simulate.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::pipeline {
namespace {

SimConfig short_config(double duration) {
  SimConfig c;
  c.duration = duration;
  return c;
}

AnalysisRequest request(const inference::Coefficients& c) {
  AnalysisRequest r;
  r.config.ttl_mode = "explicit";
  r.config.ttl_values.assign(c.begin(), c.end());
  r.config.estimator_names = {"ls", "tikhonov-heuristic"};
  r.config.estimators = {Estimator::ls, Estimator::tikhonov_heuristic};
  r.config.transient = 1000.0;
  r.config.margin = 1000.0;
  return r;
}

double max_rel(const Coefficients& a, const inference::Coefficients& b) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    num = std::max(num, std::abs(a[k] - b[k])), den = std::max(den, std::abs(b[k]));
  return num / den;
}

TEST(Pipeline, SameSeedIsBitIdenticalAndOtherSeedDiffers) {
  const SimConfig cfg = short_config(600.0);
  const SimulationData a = simulate(cfg, resolve_inputs(cfg), NoiseKey{11, 1});
  const SimulationData b = simulate(cfg, resolve_inputs(cfg), NoiseKey{11, 1});
  const SimulationData c = simulate(cfg, resolve_inputs(cfg), NoiseKey{11, 2});
  ASSERT_EQ(a.loop.series.size(), b.loop.series.size());
  for (std::size_t i = 0; i < a.loop.series.size(); ++i)
    EXPECT_EQ(a.loop.series[i].data, b.loop.series[i].data);
  for (Mosa m : all_mosas) {
    EXPECT_EQ(a.ifo.beatnotes.isi[m], b.ifo.beatnotes.isi[m]);
    EXPECT_EQ(a.ifo.beatnotes.tmi[m], b.ifo.beatnotes.tmi[m]);
    EXPECT_NE(a.ifo.beatnotes.isi[m], c.ifo.beatnotes.isi[m]);
  }
  EXPECT_NE(a.loop["dws_phi_rate/12"], c.loop["dws_phi_rate/12"]);
}

class BakedVersusReuse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    c_ = inference::random_coefficients(23e-3, NoiseKey{5, 6}, "baked");
    c_rx_ = c_;
    for (std::size_t k = 12; k < 24; ++k) c_rx_[k] = 0;
    // Laser noise off: it cancels in TDI, but its rounding in the 16 Hz beatnotes (~85 Hz rms per
    // sample against a 5 µHz in-band TTL) leaves 1.4e-7 of the TTL in band (7e-8…1.1e-7 in Ĉ),
    // the floor of double precision, not of the algebra tested here. Every other noise is on.
    SimConfig cfg = short_config(5000.0);
    cfg.laser = false;
    plain_ = std::make_unique<PreparedSimulation>(simulate(cfg, resolve_inputs(cfg), NoiseKey{21, 3}));
    baked_ = std::make_unique<PreparedSimulation>(
        simulate(cfg, resolve_inputs(cfg), NoiseKey{21, 3}, {}, {}, &c_));
    baked_rx_ = std::make_unique<PreparedSimulation>(
        simulate(cfg, resolve_inputs(cfg), NoiseKey{21, 3}, {}, {}, &c_rx_));
  }
  static void TearDownTestSuite() {
    plain_.reset();
    baked_.reset();
    baked_rx_.reset();
  }
  // Largest relative difference of Ĉ between the reuse model on the plain run and the baked run.
  static double reuse_vs_baked(const inference::Coefficients& c, const PreparedSimulation& baked) {
    const TaskResult reuse = analyse(*plain_, request(c));
    const TaskResult inside = analyse(baked, request(inference::Coefficients{}));  // TTL already inside
    double worst = 0;
    for (std::size_t e = 0; e < reuse.estimators.size(); ++e) {
      inference::Coefficients b;
      std::copy(inside.estimators[e].c_hat.begin(), inside.estimators[e].c_hat.end(), b.begin());
      const double d = max_rel(reuse.estimators[e].c_hat, b);
      std::cout << reuse.estimators[e].name << ": reuse vs baked max |ΔĈ|/max|Ĉ| = " << d << "\n";
      worst = std::max(worst, d);
    }
    return worst;
  }
  static inline inference::Coefficients c_{}, c_rx_{};
  static inline std::unique_ptr<PreparedSimulation> plain_, baked_, baked_rx_;
};

// Reuse agrees with a run that bakes C into the readout to 1e-9 relative in Ĉ — for the Rx
// terms alone (the same linear operation on both paths) and for all 24 (Tx delayed at 16 Hz in the
// instrument, at 4 Hz by TDI's Ḋ_ij in the reuse model).
TEST_F(BakedVersusReuse, RxTermsAgree) { EXPECT_LE(reuse_vs_baked(c_rx_, *baked_rx_), 1e-9); }
TEST_F(BakedVersusReuse, AllTermsAgree) { EXPECT_LE(reuse_vs_baked(c_, *baked_), 1e-9); }

TEST_F(BakedVersusReuse, SubtractingTrueTtlRestoresNoTtlReadout) {
  const SimulationData& p = plain_->data();
  const SimulationData& b = baked_->data();
  const tdi::MichelsonTdi tdi(p.ifo.delays);
  const inference::RegressorInputs truth(plain_->views().truth, p.ifo.delays);
  const tdi::LinkSeries eta_plain = tdi::intermediate_variables(p.ifo.beatnotes, p.ifo.delays);
  const tdi::LinkSeries eta_baked = tdi::intermediate_variables(b.ifo.beatnotes, b.ifo.delays);
  const std::vector<tdi::LinkInputs> extra{tdi::inputs_of(eta_baked), tdi::inputs_of(eta_plain)};
  const std::vector<tdi::Michelson> all = inference::tdi_columns(tdi, truth, extra);
  inference::FilterSpec spec;
  spec.margin = 1000.0;
  spec.transient = 1000.0;
  const inference::Segment seg = inference::plan_segment(spec, p.ifo.grid.size, p.ifo.grid.fs(),
                                                         p.ifo.grid.t0, inference::common_valid(all));
  const inference::Filter bp = inference::band_pass(spec, p.ifo.grid.fs());
  const Eigen::VectorXd with_ttl = inference::stack(all[24], bp, seg);
  const Eigen::VectorXd without = inference::stack(all[25], bp, seg);
  const Eigen::MatrixXd a_true = inference::stack_columns(std::span(all.data(), 24), bp, seg);
  const Eigen::Map<const Eigen::VectorXd> c(c_.data(), 24);
  const Eigen::VectorXd ttl = with_ttl - without;
  const double residual = (with_ttl - a_true * c - without).norm() / std::sqrt(double(ttl.size()));
  const double ttl_rms = ttl.norm() / std::sqrt(double(ttl.size()));
  std::cout << "in-band TTL RMS " << ttl_rms << " Hz, residual after subtraction " << residual
            << " Hz (ratio " << residual / ttl_rms << ")\n";
  EXPECT_GT(ttl_rms, 1e-7);
  EXPECT_LE(residual, 1e-6 * ttl_rms);
}

TEST_F(BakedVersusReuse, RepeatedAnalysisIsBitIdentical) {
  const TaskResult first = analyse(*plain_, request(c_));
  const TaskResult again = analyse(*plain_, request(c_));
  for (std::size_t k = 0; k < 24; ++k) EXPECT_EQ(first.estimators[0].c_hat[k], again.estimators[0].c_hat[k]);
}

}  // namespace
}  // namespace ttlsim::pipeline
