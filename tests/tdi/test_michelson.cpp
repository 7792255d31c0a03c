// Michelson X, Y, Z against analytic transfer functions (static arms), AET orthogonality, and
// the Doppler-delay chains against closed-form time-varying delays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "tdi/delays.hpp"
#include "tdi/michelson.hpp"
#include "tdi/michelson_response.hpp"

namespace ttlsim::tdi {
namespace {

constexpr double fs = 4.0;
using cplx = std::complex<double>;

Delays constant_delays(const PerMosa<double>& tau, std::size_t n) {
  Delays d;
  d.fs = fs;
  for (Mosa m : all_mosas) {
    d.tau[m].assign(n, tau[m]);
    d.tau_dot[m].assign(n, 0.0);
  }
  return d;
}

// Six independent uniform [−1, 1) series of n samples, link by link from one generator.
PerMosa<std::vector<double>> random_links(std::size_t n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PerMosa<std::vector<double>> eta;
  for (Mosa m : all_mosas) {
    eta[m].resize(n);
    for (auto& v : eta[m]) v = u(gen);
  }
  return eta;
}

// Arms drifting linearly: τ_m(t) = τ0 + step·m + rate·(1 + m)·t, m the link index.
Delays drifting_delays(std::size_t n, double tau0, double step, double rate) {
  Delays d;
  d.fs = fs;
  for (Mosa m : all_mosas) {
    const double i = static_cast<double>(index(m));
    d.tau_dot[m].assign(n, rate * (1.0 + i));
    d.tau[m].resize(n);
    for (std::size_t k = 0; k < n; ++k)
      d.tau[m][k] = tau0 + step * i + d.tau_dot[m][k] * static_cast<double>(k) / fs;
  }
  return d;
}

using testing::michelson_response;

double transfer_error(const PerMosa<double>& tau, double f) {
  const std::size_t n = 2000;
  const double omega = 2 * std::numbers::pi * f, phase = 0.4;
  const Delays delays = constant_delays(tau, n);
  const MichelsonTdi tdi(delays);
  double worst = 0.0;
  for (Mosa src : all_mosas) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = std::cos(omega * static_cast<double>(k) / fs + phase);
    LinkInputs in;
    in.link[src] = x;
    const Michelson m = tdi(in);
    EXPECT_GT(m.last_valid - m.first_valid, n - 300);
    const std::vector<double>* out[3] = {&m.x, &m.y, &m.z};
    for (int var = 0; var < 3; ++var) {
      const cplx h = michelson_response(var, src, tau, omega);
      for (std::size_t k = m.first_valid; k < m.last_valid; ++k) {
        const double expect = std::real(h * std::exp(cplx(0, omega * static_cast<double>(k) / fs + phase)));
        worst = std::max(worst, std::abs((*out[var])[k] - expect));
      }
    }
  }
  return worst;
}

// Static equal-arm constellation, sinusoid in one link: analytic transfer within 1e-6.
TEST(Michelson, EqualArmTransferFunction) {
  PerMosa<double> tau;
  for (Mosa m : all_mosas) tau[m] = 2.5e9 / 299792458.0;
  for (double f : {0.01, 0.05, 0.2}) {
    const double e = transfer_error(tau, f);
    std::cout << "equal arms, f = " << f << " Hz: max |X,Y,Z − analytic| = " << e << "\n";
    EXPECT_LE(e, 1e-6) << "f = " << f;
  }
}

TEST(Michelson, UnequalArmTransferFunction) {
  PerMosa<double> tau;
  tau[Mosa::m12] = 8.301;
  tau[Mosa::m21] = 8.3023;
  tau[Mosa::m13] = 8.45;
  tau[Mosa::m31] = 8.4488;
  tau[Mosa::m23] = 8.1917;
  tau[Mosa::m32] = 8.1931;
  for (double f : {0.01, 0.05, 0.2}) {
    const double e = transfer_error(tau, f);
    std::cout << "unequal arms, f = " << f << " Hz: max |X,Y,Z − analytic| = " << e << "\n";
    EXPECT_LE(e, 1e-6) << "f = " << f;
  }
}

// The valid range: the longest chain of X (7 links) delays by 7τ, plus the stencil half-width.
TEST(Michelson, ValidRangeCoversLongestChain) {
  const std::size_t n = 1000;
  PerMosa<double> tau;
  for (Mosa m : all_mosas) tau[m] = 8.3;
  const Delays delays = constant_delays(tau, n);
  const MichelsonTdi tdi(delays);
  const std::vector<double> x(n, 1.0);
  LinkInputs in;
  in.link[Mosa::m12] = x;
  const Michelson m = tdi(in);
  // Stencil of Ḋ_{12131312}: shift −58.1 s = −232.4 samples → starts at k − 233 − 15 ≥ 0.
  EXPECT_EQ(m.first_valid, 248u);
  EXPECT_EQ(m.last_valid, n);
  // An input valid only from sample 100 moves the first valid output by 100.
  in.valid = {100, n};
  EXPECT_EQ(tdi(in).first_valid, 348u);
}

TEST(Michelson, AetIsOrthogonal) {
  const std::size_t n = 3000;
  PerMosa<double> tau;
  for (Mosa m : all_mosas) tau[m] = 8.2 + 0.05 * static_cast<double>(index(m));
  const Delays delays = constant_delays(tau, n);
  const MichelsonTdi tdi(delays);
  const PerMosa<std::vector<double>> eta = random_links(n, 7);
  LinkInputs in;
  for (Mosa m : all_mosas) in.link[m] = eta[m];
  const Michelson m = tdi(in);
  const Orthogonal o = aet(m);
  EXPECT_EQ(o.first_valid, m.first_valid);
  double exyz = 0.0, eaet = 0.0;
  for (std::size_t k = m.first_valid; k < m.last_valid; ++k) {
    exyz += m.x[k] * m.x[k] + m.y[k] * m.y[k] + m.z[k] * m.z[k];
    eaet += o.a[k] * o.a[k] + o.e[k] * o.e[k] + o.t[k] * o.t[k];
  }
  ASSERT_GT(exyz, 1.0);
  EXPECT_LE(std::abs(eaet - exyz) / exyz, 1e-12);
  std::cout << std::setprecision(17) << "XYZ energy " << exyz << ", AET energy " << eaet << "\n";
}

// Time-varying delays τ_ij(t) = τ0 + a·sin(Ωt + φ_ij): the chain Ḋ_12131 on a sinusoid against
// the closed form, s = −τ_12(t) − τ_21(t + s_1) − τ_13(t + s_2) − τ_31(t + s_3) and the product of
// (1 − τ̇) at those times. τ̈ is large enough that reading τ̇ at the wrong time would show.
TEST(DopplerDelay, ChainMatchesClosedForm) {
  const std::size_t n = 4000;
  const double a = 2e-3, big_omega = 2 * std::numbers::pi / 900.0;
  auto tau = [&](Mosa m, double t) {
    return 8.3 + 0.01 * static_cast<double>(index(m)) + a * std::sin(big_omega * t + index(m));
  };
  auto tau_dot = [&](Mosa m, double t) { return a * big_omega * std::cos(big_omega * t + index(m)); };
  Delays d;
  d.fs = fs;
  for (Mosa m : all_mosas) {
    d.tau[m].resize(n);
    d.tau_dot[m].resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      d.tau[m][k] = tau(m, static_cast<double>(k) / fs);
      d.tau_dot[m][k] = tau_dot(m, static_cast<double>(k) / fs);
    }
  }
  const double f0 = 0.11;
  auto sig = [&](double t) { return std::sin(2 * std::numbers::pi * f0 * t + 0.2); };
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = sig(static_cast<double>(k) / fs);
  const Chain c = chain("12131");
  const auto r = doppler_delay(d, c, x);
  ASSERT_GT(r.valid.size(), n - 200);
  double worst = 0.0, worst_wrong_time = 0.0;
  for (std::size_t k = r.valid.first; k < r.valid.last; ++k) {
    const double t = static_cast<double>(k) / fs;
    double s = 0.0, dop = 1.0, dop0 = 1.0;
    for (Mosa m : c) {
      dop *= 1.0 - tau_dot(m, t + s);
      dop0 *= 1.0 - tau_dot(m, t);  // mutation: every τ̇ read at t
      s -= tau(m, t + s);
    }
    worst = std::max(worst, std::abs(r.y[k] - dop * sig(t + s)));
    worst_wrong_time = std::max(worst_wrong_time, std::abs(r.y[k] - dop0 * sig(t + s)));
  }
  std::cout << "chain 12131: max error " << worst << ", with every tau_dot at t: " << worst_wrong_time
            << "\n";
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(worst_wrong_time, 1e-7);  // the check resolves where each τ̇ is evaluated
}

}  // namespace
}  // namespace ttlsim::tdi

namespace ttlsim::tdi {
namespace {

// TDI is linear: X, Y, Z of the six η together equal the sum over single-link inputs evaluated
// in one batch, and a set's result does not depend on the other sets of its batch (the TTL
// regressors rely on both).
TEST(Michelson, LinearAndBatchIndependent) {
  const std::size_t n = 3000;
  const Delays d = drifting_delays(n, 8.2, 0.03, 1e-8);
  const MichelsonTdi tdi(d);
  const PerMosa<std::vector<double>> eta = random_links(n, 11);
  std::vector<LinkInputs> sets(1 + n_mosa);
  for (Mosa m : all_mosas) {
    sets[0].link[m] = eta[m];
    sets[1 + index(m)].link[m] = eta[m];
  }
  const auto batch = tdi.evaluate(sets);
  const Michelson alone = tdi(sets[0]);
  EXPECT_EQ(alone.x, batch[0].x);
  EXPECT_EQ(alone.z, batch[0].z);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = batch[0].first_valid; k < batch[0].last_valid; ++k) {
    double sx = 0.0;
    for (std::size_t s = 1; s < sets.size(); ++s) {
      EXPECT_EQ(batch[s].first_valid, batch[0].first_valid);
      sx += batch[s].x[k];
    }
    worst = std::max(worst, std::abs(sx - batch[0].x[k]));
    scale = std::max(scale, std::abs(batch[0].x[k]));
  }
  EXPECT_LE(worst, 1e-12 * scale);
}

// Outputs written into recycled series (filled with NaN here, plus one of the wrong length) have
// the bits of fresh, zero-initialised ones: every output's first term is assigned, samples outside
// the valid range and outputs no term reaches (an empty set, a link that Y does not read) are zero.
TEST(Michelson, RecycledOutputsAreFreshOnesBitForBit) {
  const std::size_t n = 3000;
  const Delays d = drifting_delays(n, 8.3, 0.02, 2e-8);
  const MichelsonTdi tdi(d);
  const PerMosa<std::vector<double>> eta = random_links(n, 5);
  std::vector<LinkInputs> sets(3);
  for (Mosa m : all_mosas) sets[0].link[m] = eta[m];
  sets[1].link[Mosa::m31] = eta[Mosa::m31];  // reaches X and Z only
  const auto fresh = tdi.evaluate(sets);
  std::vector<Michelson> old = fresh;
  for (Michelson& m : old)
    for (auto* v : {&m.x, &m.y, &m.z}) v->assign(n, std::numeric_limits<double>::quiet_NaN());
  old[1].y.resize(n / 2);
  const auto again = tdi.evaluate(sets, std::move(old));
  const auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  for (std::size_t s = 0; s < sets.size(); ++s) {
    EXPECT_TRUE(same_bits(again[s].x, fresh[s].x)) << "set " << s;
    EXPECT_TRUE(same_bits(again[s].y, fresh[s].y)) << "set " << s;
    EXPECT_TRUE(same_bits(again[s].z, fresh[s].z)) << "set " << s;
    EXPECT_EQ(again[s].first_valid, fresh[s].first_valid);
  }
  EXPECT_TRUE(std::all_of(again[1].y.begin(), again[1].y.end(), [](double v) { return v == 0.0; }));
  EXPECT_TRUE(std::all_of(again[2].x.begin(), again[2].x.end(), [](double v) { return v == 0.0; }));
  EXPECT_NE(again[1].x[n / 2], 0.0);
}

}  // namespace
}  // namespace ttlsim::tdi
