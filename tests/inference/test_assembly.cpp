// assemble(): one TDI call for the DWS regressors, the true-rate regressors and the readout; the
// split readout model against a readout with the TTL baked in, with and without a fit window.
#include <gtest/gtest.h>

#include <iostream>

#include "core/error.hpp"
#include "inference/assembly.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

TEST(Assembly, NoiseFreeSplitRecoversC) {
  const std::size_t n = 20000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const AngleRates r = test::random_rates(n, 1e-9);
  FitInputs in;
  in.dws = r;
  in.truth = r;
  in.delays = &d;
  const FitProblem fp = assemble(in);
  ASSERT_TRUE(fp.sigma_inst.has_value());
  EXPECT_EQ(*fp.sigma_inst, 0.0);
  const Coefficients c = random_coefficients(23e-3, NoiseKey{1, 1}, "assembly");
  EXPECT_LE(test::max_rel(fp.model.solve(fp.readout.at(c)), c), 1e-6);
  ASSERT_TRUE(fp.residual.has_value());
  EXPECT_EQ((*fp.residual)(c, c).max, 0.0);
}

TEST(Assembly, SplitEqualsBakedWithWindow) {
  const std::size_t n = 24000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const AngleRates truth = test::random_rates(n, 1e-9);
  AngleRates dws = truth;
  for (Mosa m : all_mosas) {
    const auto e = test::band_limited(n, "a/eta" + std::string(name(m)), 0.1e-9, 3, 1e-3, 0.5);
    for (std::size_t k = 0; k < n; ++k) dws.eta[m][k] += e[k];
  }
  tdi::LinkSeries noise;
  for (Mosa m : all_mosas)
    noise.link[m] = test::band_limited(n, "a/noise" + std::string(name(m)), 3e-6, 3, 1e-3, 0.5);
  const Coefficients c = equal_coefficients(23e-3);
  const tdi::LinkSeries ttl = ttl_readout(RegressorInputs(truth, d), c);
  tdi::LinkSeries baked = noise;
  for (Mosa m : all_mosas)
    for (std::size_t k = 0; k < n; ++k) baked.link[m][k] += ttl.link[m][k];
  baked.valid = ttl.valid;
  noise.valid = {0, n};
  FitInputs split;
  split.dws = dws;
  split.truth = truth;
  split.delays = &d;
  split.readout = tdi::inputs_of(noise);
  split.t_start = 100.0;
  split.filter.window = FitWindow{1300.0, 4900.0};
  split.residual = false;
  FitInputs bk = split;
  bk.truth.reset();
  bk.readout = tdi::inputs_of(baked);
  const FitProblem a = assemble(split), b = assemble(bk);
  EXPECT_EQ(a.segment.fit_first, 4800u);
  EXPECT_EQ(a.segment.fit_last, 19201u);
  EXPECT_FALSE(b.sigma_inst.has_value());
  for (double lam : {0.0, heuristic_lambda(0.1e-9)}) {
    const Coefficients ca = a.model.solve(a.readout.at(c), lam), cb = b.model.solve(b.readout.at(c), lam);
    std::cout << "split vs baked (window), lambda " << lam << ": " << test::max_rel(ca, cb) << "; |Ĉ − C|/C "
              << test::max_rel(ca, c) << "\n";
    EXPECT_LE(test::max_rel(ca, cb), 1e-9);
  }
  FitInputs bad = split;
  bad.filter.window = FitWindow{500.0, 4900.0};
  EXPECT_THROW(assemble(bad), InputError);
  bad.dws.reset();
  EXPECT_THROW(assemble(bad), InputError);
}

}  // namespace
}  // namespace ttlsim::inference
