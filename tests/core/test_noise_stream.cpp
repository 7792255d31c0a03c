// NoiseStream: counter-based Philox4x64-10 streams keyed by (campaign seed, task key, name).
// Golden values come from an independent pure-Python Philox (tests/core/golden_noise_stream.py,
// itself checked against Random123's known-answer vectors).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/noise_stream.hpp"

using namespace ttlsim;

namespace {

constexpr NoiseKey golden_key{20260101, 7};

std::vector<double> gaussians(NoiseStream s, std::size_t n) {
  std::vector<double> v(n);
  s.gaussian(v);
  return v;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

TEST(NoiseStream, Fnv1aPublishedVectors) {
  // Test vectors of the FNV reference (Fowler, Noll, Vo; IETF draft-eastlake-fnv).
  static_assert(fnv1a64("") == 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(fnv1a64("laser/12"), 0x049b2e5d14dcad3eULL);  // golden_noise_stream.py
}

TEST(NoiseStream, MatchesIndependentPythonPhilox) {
  const double golden_uniform[] = {
      0.27363634674800374, 0.5413097108094517, 0.35423811302169794, 0.3663177212607217, 0.6860479302469399,
      0.9958935093939768,  0.5861173066606825, 0.05836618293406037, 0.7192636570470806, 0.7790606019350083};
  const double golden_gaussian[] = {-0.5927594870039027, -1.1422695768038467, 1.5993597061200528,
                                    -0.4405883572550859, -0.6817270421863526, -1.5535711502193996,
                                    -1.1551109912315178, 0.05453101930554477, -0.011191287577774234,
                                    -0.7913399185150687};
  const double golden_substream_gaussian[] = {1.762905839174883,  -0.5567933339506899, -0.24379373324524142,
                                              -1.129333148821664, -0.756641094079274,  -0.0455195136176202};
  NoiseStream u(golden_key, "laser/12");
  for (double g : golden_uniform) EXPECT_EQ(u.uniform(), g);  // exact: integer → double arithmetic only
  NoiseStream g(golden_key, "laser/12");
  // Box–Muller goes through libm sin/cos/log: agree to a few ulp.
  for (double x : golden_gaussian) EXPECT_NEAR(g.gaussian(), x, 4e-16 * std::max(1.0, std::abs(x)));
  NoiseStream s = NoiseStream(golden_key, "laser/12").substream("f-4");
  for (double x : golden_substream_gaussian) EXPECT_NEAR(s.gaussian(), x, 4e-16 * std::max(1.0, std::abs(x)));
}

TEST(NoiseStream, SameKeySameNumbers) {
  NoiseStream a(golden_key, "oms/isi/23");
  NoiseStream b(golden_key, "oms/isi/23");
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a.gaussian(), b.gaussian());
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a.uniform(), b.uniform());
  EXPECT_EQ(a.position(), 20000u);
}

TEST(NoiseStream, SeedTaskAndNameAllChangeTheNumbers) {
  const double ref = NoiseStream(golden_key, "x").gaussian();
  EXPECT_NE(NoiseStream(NoiseKey{golden_key.word0 + 1, golden_key.word1}, "x").gaussian(), ref);
  EXPECT_NE(NoiseStream(NoiseKey{golden_key.word0, golden_key.word1 + 1}, "x").gaussian(), ref);
  EXPECT_NE(NoiseStream(golden_key, "y").gaussian(), ref);
  // Seed and task key are not interchangeable.
  EXPECT_NE(NoiseStream(NoiseKey{golden_key.word1, golden_key.word0}, "x").gaussian(), ref);
}

TEST(NoiseStream, NumbersDoNotDependOnOtherStreamsOrDrawOrder) {
  const std::size_t n = 1000;
  const std::vector<double> alone = gaussians(NoiseStream(golden_key, "laser/31"), n);

  // Other streams drawn first, then interleaved draws of three streams in a shuffled pattern.
  NoiseStream other1(golden_key, "laser/13");
  NoiseStream other2(NoiseKey{1, 2}, "laser/31");
  for (int i = 0; i < 777; ++i) other1.gaussian();
  NoiseStream target(golden_key, "laser/31");
  std::vector<double> interleaved;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < i % 5; ++k) other1.uniform();
    if (i % 3 == 0) other2.gaussian();
    interleaved.push_back(target.gaussian());
  }
  EXPECT_EQ(alone, interleaved);

  // Bulk fills of irregular sizes (cache path and whole-block path) give the same numbers.
  NoiseStream bulk(golden_key, "laser/31");
  std::vector<double> blocks(n);
  std::size_t i = 0;
  for (std::size_t len : {1u, 2u, 5u, 3u, 64u, 7u, 4u}) {
    bulk.gaussian(std::span(blocks).subspan(i, len));
    i += len;
  }
  bulk.gaussian(std::span(blocks).subspan(i));
  EXPECT_EQ(bulk.position(), n);
  EXPECT_EQ(alone, blocks);
}

TEST(NoiseStream, SubstreamIsTheStreamOfTheJoinedName) {
  const NoiseStream parent(golden_key, "tm");
  EXPECT_EQ(gaussians(parent.substream("12"), 100), gaussians(NoiseStream(golden_key, "tm/12"), 100));
  // A substream starts at draw 0 whatever the parent has drawn.
  NoiseStream used = parent;
  for (int i = 0; i < 13; ++i) used.gaussian();
  EXPECT_EQ(gaussians(used.substream("12"), 100), gaussians(parent.substream("12"), 100));
}

TEST(NoiseStream, DifferentStreamsAreUncorrelated) {
  const std::size_t n = 1'000'000;
  const double bound = 5.0 / std::sqrt(static_cast<double>(n));
  const std::vector<double> ref = gaussians(NoiseStream(golden_key, "laser/12"), n);
  const NoiseStream others[] = {
      NoiseStream(golden_key, "laser/13"),                         // neighbouring name
      NoiseStream(golden_key, "laser/12").substream("white"),      // substream of the same name
      NoiseStream(NoiseKey{golden_key.word0, 8}, "laser/12"),      // next task
      NoiseStream(NoiseKey{golden_key.word0 + 1, 7}, "laser/12"),  // next seed
  };
  for (const NoiseStream& o : others) EXPECT_LT(std::abs(correlation(ref, gaussians(o, n))), bound);
  // Uniforms and Gaussians of the same stream and index come from disjoint counters.
  NoiseStream u(golden_key, "laser/12");
  std::vector<double> uni(n);
  for (double& x : uni) x = u.uniform();
  EXPECT_LT(std::abs(correlation(ref, uni)), bound);
  // No serial correlation, including across the pairs and blocks of four of the Philox output.
  for (std::size_t lag = 1; lag <= 8; ++lag) {
    const std::vector<double> a(ref.begin(), ref.end() - static_cast<std::ptrdiff_t>(lag));
    const std::vector<double> b(ref.begin() + static_cast<std::ptrdiff_t>(lag), ref.end());
    EXPECT_LT(std::abs(correlation(a, b)), bound) << "lag " << lag;
  }
}

TEST(NoiseStream, UniformMoments) {
  const std::size_t n = 1'000'000;
  NoiseStream s(golden_key, "uniform-moments");
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  std::vector<std::size_t> bins(10, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = s.uniform();
    sum += x;
    sum2 += x * x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    ++bins[static_cast<std::size_t>(x * 10.0)];
  }
  const double nd = static_cast<double>(n);
  const double mean = sum / nd;
  const double var = sum2 / nd - mean * mean;
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Mean 1/2 (σ = √(1/12/N)), variance 1/12 (σ = √(1/180/N) for a uniform law).
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / nd));
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / nd));
  // Equal deciles: binomial σ = √(N·0.1·0.9).
  for (std::size_t b : bins) EXPECT_NEAR(static_cast<double>(b), 0.1 * nd, 5.0 * std::sqrt(nd * 0.09));
}

TEST(NoiseStream, GaussianMomentsAndTails) {
  const std::size_t n = 1'000'000;
  const std::vector<double> x = gaussians(NoiseStream(golden_key, "gaussian-moments"), n);
  const double nd = static_cast<double>(n);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (double v : x) {
    m1 += v;
    m2 += v * v;
    m3 += v * v * v;
    m4 += v * v * v * v;
  }
  m1 /= nd;
  m2 /= nd;
  m3 /= nd;
  m4 /= nd;
  // Standard errors of the raw moments of N(0, 1): √(1/N), √(2/N), √(15/N), √(96/N).
  EXPECT_NEAR(m1, 0.0, 5.0 * std::sqrt(1.0 / nd));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / nd));
  EXPECT_NEAR(m3, 0.0, 5.0 * std::sqrt(15.0 / nd));
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / nd));
  // Tail fractions against Φ.
  for (double t : {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0}) {
    const double p = 0.5 * std::erfc(-t / std::sqrt(2.0));
    const double count =
        static_cast<double>(std::count_if(x.begin(), x.end(), [t](double v) { return v < t; }));
    EXPECT_NEAR(count / nd, p, 5.0 * std::sqrt(p * (1.0 - p) / nd)) << "threshold " << t;
  }
}
