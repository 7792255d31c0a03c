// The 24-vector layout (paper Methods: TTL) and the coefficient sets.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "inference/coefficients.hpp"

namespace ttlsim::inference {
namespace {

TEST(Layout, PaperOrder) {
  // Rx η, Rx φ, Tx η, Tx φ, each in {12, 13, 23, 21, 31, 32}.
  EXPECT_EQ(coeff_name(0), "Rx12eta");
  EXPECT_EQ(coeff_name(5), "Rx32eta");
  EXPECT_EQ(coeff_name(6), "Rx12phi");
  EXPECT_EQ(coeff_name(9), "Rx21phi");
  EXPECT_EQ(coeff_name(12), "Tx12eta");
  EXPECT_EQ(coeff_name(22), "Tx31phi");
  EXPECT_EQ(coeff_name(23), "Tx32phi");
  std::set<std::string> names;
  for (std::size_t k = 0; k < n_coeff; ++k) {
    names.insert(coeff_name(k));
    EXPECT_EQ(coeff_index(coeff_name(k)), k);
    const CoeffId c = coeff_id(k);
    EXPECT_EQ(coeff_index(c.side, c.angle, c.mosa), k);
  }
  EXPECT_EQ(names.size(), n_coeff);
}

TEST(Layout, TxBelongsToTransmittingMosa) {
  // C^Tx_12 acts in link 21 (light sent by MOSA 12, received by MOSA 21); Rx acts in its own link.
  EXPECT_EQ(link_of(coeff_id(coeff_index("Tx12eta"))), Mosa::m21);
  EXPECT_EQ(link_of(coeff_id(coeff_index("Tx31phi"))), Mosa::m13);
  EXPECT_EQ(link_of(coeff_id(coeff_index("Tx23eta"))), Mosa::m32);
  EXPECT_EQ(link_of(coeff_id(coeff_index("Rx12eta"))), Mosa::m12);
  EXPECT_EQ(link_of(coeff_id(coeff_index("Rx31phi"))), Mosa::m31);
}

TEST(Layout, BadNames) {
  EXPECT_THROW(coeff_index("Rx11eta"), InputError);
  EXPECT_THROW(coeff_index("rx12eta"), InputError);
  EXPECT_THROW(coeff_name(24), InputError);
}

TEST(CoefficientSets, Equal) {
  for (double v : equal_coefficients(23e-3)) EXPECT_EQ(v, 23e-3);
  for (double v : equal_coefficients(0.0)) EXPECT_EQ(v, 0.0);
}

TEST(CoefficientSets, RandomIsUniformDeterministicAndKeyedByVariant) {
  const NoiseKey key{42, 7};
  const Coefficients a = random_coefficients(23e-3, key, "random-1");
  EXPECT_EQ(a, random_coefficients(23e-3, key, "random-1"));
  EXPECT_NE(a, random_coefficients(23e-3, key, "random-2"));
  EXPECT_NE(a, random_coefficients(23e-3, NoiseKey{43, 7}, "random-1"));
  // The draw is the analysis stream "analysis/ttl-coefficients/<variant>", u ↦ a(2u − 1).
  NoiseStream s(key, "analysis/ttl-coefficients/random-1");
  for (std::size_t k = 0; k < n_coeff; ++k) EXPECT_DOUBLE_EQ(a[k], 23e-3 * (2 * s.uniform() - 1));
  // Many draws: inside [−a, a], mean ~0, variance a²/3.
  double sum = 0, sum2 = 0;
  const int draws = 400;
  for (int v = 0; v < draws; ++v)
    for (double c : random_coefficients(1.0, key, std::to_string(v))) {
      EXPECT_LE(std::abs(c), 1.0);
      sum += c, sum2 += c * c;
    }
  const double n = draws * 24.0;
  EXPECT_NEAR(sum / n, 0.0, 4 * std::sqrt(1.0 / 3 / n));
  EXPECT_NEAR(sum2 / n, 1.0 / 3, 0.02);
  EXPECT_THROW(random_coefficients(-1.0, key, "x"), InputError);
}

TEST(CoefficientSets, Explicit) {
  std::vector<double> v(24);
  for (int k = 0; k < 24; ++k) v[k] = 1e-3 * k;
  const Coefficients c = explicit_coefficients(v);
  EXPECT_EQ(c[17], 17e-3);
  v.pop_back();
  EXPECT_THROW(explicit_coefficients(v), InputError);
  v.push_back(std::nan(""));
  EXPECT_THROW(explicit_coefficients(v), InputError);
}

}  // namespace
}  // namespace ttlsim::inference
