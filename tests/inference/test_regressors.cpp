// Regressors and the TTL readout term (paper Methods: TTL): sign and Doppler delay of the
// per-link inputs, single-coefficient injections against the analytic static equal-arm TDI
// transfer function, S_TTL = A·C through TDI, and the column coincidences of X alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "inference/regressors.hpp"
#include "synthetic.hpp"

namespace ttlsim::inference {
namespace {

using cplx = std::complex<double>;
using test::fs;
constexpr double k_nu = constants::nu0 / constants::c;

// Rx-only coefficients: S_TTL^ij = −(ν0/c)·C·α̇_ij exactly; a positive coefficient and a positive
// rate reduce the frequency (paper: "a positive coefficient corresponds to a phase reduction").
TEST(TtlReadout, RxTermSignAndValue) {
  const std::size_t n = 500;
  const AngleRates r = test::random_rates(n, 1e-9);
  const RegressorInputs in(r, test::kepler_like_delays(n));
  Coefficients c{};
  c[coeff_index("Rx13phi")] = 0.023;
  c[coeff_index("Rx13eta")] = -0.01;
  const tdi::LinkSeries s = ttl_readout(in, c);
  for (std::size_t k = 0; k < n; ++k) {
    const double expect = -k_nu * (0.023 * r.phi[Mosa::m13][k] - 0.01 * r.eta[Mosa::m13][k]);
    EXPECT_NEAR(s.link[Mosa::m13][k], expect, 1e-14 * k_nu * 0.03 * 1e-9);
    for (Mosa m : {Mosa::m12, Mosa::m23, Mosa::m21, Mosa::m31, Mosa::m32}) EXPECT_EQ(s.link[m][k], 0.0);
  }
  std::vector<double> one(n, 1e-9);
  AngleRates pos;
  for (Mosa m : all_mosas) pos.eta[m] = one, pos.phi[m] = one;
  Coefficients cp{};
  cp[coeff_index("Rx12eta")] = 0.023;
  EXPECT_LT(ttl_readout(RegressorInputs(pos, test::kepler_like_delays(n)), cp).link[Mosa::m12][10], 0.0);
}

// Tx of MOSA ji in link ij: −(ν0/c)(1 − τ̇_ij)α̇_ji(t − τ_ij) (closed form for a sinusoid and the
// linearly drifting delay).
TEST(TtlReadout, TxTermIsDopplerDelayedDistantRate) {
  const std::size_t n = 2000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const double f0 = 0.037, amp = 1e-9;
  AngleRates r;
  for (Mosa m : all_mosas) {
    r.eta[m].resize(n);
    r.phi[m].resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = double(k) / fs;
      r.eta[m][k] = amp * std::sin(2 * std::numbers::pi * f0 * t + index(m));
      r.phi[m][k] = amp * std::cos(2 * std::numbers::pi * 1.3 * f0 * t + index(m));
    }
  }
  const RegressorInputs in(r, d);
  Coefficients c{};
  c[coeff_index("Tx12eta")] = 0.02;  // acts in link 21
  c[coeff_index("Tx12phi")] = 0.03;
  const tdi::LinkSeries s = ttl_readout(in, c);
  double worst = 0;
  for (std::size_t k = s.valid.first; k < s.valid.last; ++k) {
    const double t = double(k) / fs, tau = d.tau[Mosa::m21][k], dot = d.tau_dot[Mosa::m21][k];
    const double te = t - tau;
    const double expect = -k_nu * (1 - dot) *
                          (0.02 * amp * std::sin(2 * std::numbers::pi * f0 * te + index(Mosa::m12)) +
                           0.03 * amp * std::cos(2 * std::numbers::pi * 1.3 * f0 * te + index(Mosa::m12)));
    worst = std::max(worst, std::abs(s.link[Mosa::m21][k] - expect));
  }
  EXPECT_GT(s.valid.size(), n - 100);
  EXPECT_LE(worst, 1e-9 * k_nu * amp * 0.05);
  for (Mosa m : {Mosa::m12, Mosa::m13, Mosa::m23, Mosa::m31, Mosa::m32})
    for (double v : s.link[m]) EXPECT_EQ(v, 0.0);
}

// Static equal-arm response of Michelson variable var (0 X, 1 Y, 2 Z) to e^{iωt} in one link,
// from Eq. def-tdi-operator with commuting delays D = e^{−iωτ}: for spacecraft i of the variable
// and j = i+1, k = i+2, η_ik and D_ik η_ki get (1 − D²)(1 − D⁴), η_ij and D_ij η_ji get
// −(1 − D²)(1 − D⁴).
cplx equal_arm_response(int var, Mosa link, double omega, double tau) {
  const int i = var + 1, j = i % 3 + 1, k = j % 3 + 1;
  const cplx D = std::exp(cplx(0, -omega * tau));
  const cplx p = (1.0 - D * D) * (1.0 - D * D * D * D);
  if (link == mosa_of(i, k)) return p;
  if (link == mosa_of(k, i)) return p * D;
  if (link == mosa_of(i, j)) return -p;
  if (link == mosa_of(j, i)) return -p * D;
  return 0.0;
}

// Every single-coefficient injection, through ttl_readout and TDI, against the analytic transfer:
// Rx of MOSA ij: −(ν0/c)·C·H_var(ij); Tx of MOSA ji: −(ν0/c)·C·e^{−iωτ}·H_var(ij).
TEST(TtlReadout, SingleCoefficientInjectionMatchesAnalyticTransfer) {
  const std::size_t n = 3000;
  const double tau = 2.5e9 / constants::c, amp = 1e-6, level = 0.023;
  const tdi::Delays d = test::constant_delays(tau, n);
  const tdi::MichelsonTdi tdi(d);
  for (double f : {0.02, 0.05}) {
    const double omega = 2 * std::numbers::pi * f;
    AngleRates r;
    for (Mosa m : all_mosas) {
      r.eta[m].resize(n);
      r.phi[m].resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        r.eta[m][k] = amp * std::cos(omega * double(k) / fs + 0.3);
        r.phi[m][k] = amp * std::cos(omega * double(k) / fs + 0.3);
      }
    }
    const RegressorInputs in(r, d);
    double worst = 0, scale = 0;
    for (std::size_t q = 0; q < n_coeff; ++q) {
      Coefficients c{};
      c[q] = level;
      const tdi::LinkSeries s = ttl_readout(in, c);
      const tdi::Michelson m = tdi(tdi::inputs_of(s));
      const CoeffId id = coeff_id(q);
      const cplx extra = id.side == Side::rx ? cplx(1.0) : std::exp(cplx(0, -omega * tau));
      const std::vector<double>* out[3] = {&m.x, &m.y, &m.z};
      for (int var = 0; var < 3; ++var) {
        const cplx h = -k_nu * level * amp * extra * equal_arm_response(var, link_of(id), omega, tau);
        scale = std::max(scale, std::abs(h));
        for (std::size_t k = m.first_valid; k < m.last_valid; ++k) {
          const double expect = std::real(h * std::exp(cplx(0, omega * double(k) / fs + 0.3)));
          worst = std::max(worst, std::abs((*out[var])[k] - expect));
        }
      }
    }
    std::cout << "f = " << f << " Hz: max |TDI[S_TTL] − analytic| = " << worst << " Hz (peak " << scale
              << " Hz)\n";
    EXPECT_LE(worst, 1e-7 * scale);
  }
}

double rel_diff(const std::vector<double>& a, const std::vector<double>& b, std::size_t first,
                std::size_t last) {
  double num = 0, den = 0;
  for (std::size_t k = first; k < last; ++k) num += (a[k] - b[k]) * (a[k] - b[k]), den += a[k] * a[k];
  return std::sqrt(num / den);
}

// In X alone the Rx21 and Tx21 columns coincide (both are Ḋ12 α̇21 inside η12 + Ḋ12 η21), and so
// do Rx31 and Tx31 (η13 + Ḋ13 η31); cyclically Rx32/Tx32, Rx12/Tx12 in Y and Rx13/Tx13, Rx23/Tx23
// in Z. The other channels separate them. Unequal, drifting arms; the two columns differ only by
// interpolation (one combined chain against Ḋ12 first, then the chain): ~1e-15 for band-limited data.
TEST(Regressors, ColumnCoincidencesOfSingleChannels) {
  const std::size_t n = 6000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const RegressorInputs in(test::random_rates(n, 1e-9), d);
  const std::vector<tdi::Michelson> cols = tdi_columns(tdi::MichelsonTdi(d), in);
  ASSERT_EQ(cols.size(), n_coeff);
  const std::array<std::array<Mosa, 2>, 3> same = {
      {{Mosa::m21, Mosa::m31}, {Mosa::m32, Mosa::m12}, {Mosa::m13, Mosa::m23}}};
  double worst_same = 0, least_other = 1e300;
  for (int var = 0; var < 3; ++var) {
    for (Mosa m : all_mosas) {
      for (Angle a : {Angle::eta, Angle::phi}) {
        const tdi::Michelson& rx = cols[coeff_index(Side::rx, a, m)];
        const tdi::Michelson& tx = cols[coeff_index(Side::tx, a, m)];
        const std::size_t f = std::max(rx.first_valid, tx.first_valid),
                          l = std::min(rx.last_valid, tx.last_valid);
        auto ch = [var](const tdi::Michelson& x) -> const std::vector<double>& {
          return var == 0 ? x.x : var == 1 ? x.y : x.z;
        };
        const double e = rel_diff(ch(rx), ch(tx), f, l);
        const bool absent =
            sc_of(m) != var + 1 && remote_sc_of(m) != var + 1;  // links unused by this channel
        if (absent) {
          EXPECT_EQ(*std::max_element(ch(rx).begin(), ch(rx).end()), 0.0);
          EXPECT_EQ(*std::max_element(ch(tx).begin(), ch(tx).end()), 0.0);
        } else if (m == same[var][0] || m == same[var][1]) {
          EXPECT_LE(e, 1e-12) << "channel " << var << " MOSA " << name(m);
          worst_same = std::max(worst_same, e);
        } else {
          least_other = std::min(least_other, e);
          EXPECT_GT(e, 0.1) << "channel " << var << " MOSA " << name(m);
        }
      }
    }
  }
  std::cout << "coinciding Rx/Tx columns: max relative difference " << worst_same
            << "; other used pairs: min " << least_other << "\n";
}

// TDI is linear: TDI[S_TTL(C)] = Σ_k C_k·column_k (both through the same MichelsonTdi, in one call).
TEST(Regressors, ReadoutIsRegressorsTimesCoefficients) {
  const std::size_t n = 4000;
  const tdi::Delays d = test::kepler_like_delays(n);
  const RegressorInputs in(test::random_rates(n, 1e-9), d);
  Coefficients c;
  for (std::size_t k = 0; k < n_coeff; ++k) c[k] = 1e-3 * (double(k) - 11.5);
  const tdi::LinkSeries s = ttl_readout(in, c);
  const tdi::LinkInputs extra = tdi::inputs_of(s);
  const std::vector<tdi::Michelson> all = tdi_columns(tdi::MichelsonTdi(d), in, {&extra, 1});
  ASSERT_EQ(all.size(), n_coeff + 1);
  const tdi::Michelson& ttl = all.back();
  double worst = 0, peak = 0;
  for (std::size_t k = ttl.first_valid; k < ttl.last_valid; ++k) {
    double sum = 0;
    for (std::size_t q = 0; q < n_coeff; ++q) sum += c[q] * all[q].x[k];
    worst = std::max(worst, std::abs(sum - ttl.x[k]));
    peak = std::max(peak, std::abs(ttl.x[k]));
  }
  EXPECT_LE(worst, 1e-12 * peak);
}

TEST(Regressors, WrongLengthIsInputError) {
  const std::size_t n = 300;
  AngleRates r = test::random_rates(n, 1e-9);
  r.phi[Mosa::m31].pop_back();
  EXPECT_THROW(RegressorInputs(r, test::kepler_like_delays(n)), InputError);
}

}  // namespace
}  // namespace ttlsim::inference
