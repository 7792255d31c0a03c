#pragma once
// The 24 TTL coefficients (paper Methods: TTL, vector C_TTL): Rx η, Rx φ, Tx η, Tx φ, each in MOSA
// order {12, 13, 23, 21, 31, 32}. An Rx entry of MOSA ij acts in link ij (the light it receives);
// a Tx entry belongs to the transmitting MOSA: C^Tx_ji acts in link ij (C^Tx_12 in link 21).
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "core/indexing.hpp"
#include "core/noise_stream.hpp"

namespace ttlsim::inference {

inline constexpr std::size_t n_coeff = 24;
using Coefficients = std::array<double, n_coeff>;  // [m/rad]

enum class Side { rx, tx };
enum class Angle { eta, phi };

struct CoeffId {
  Side side;
  Angle angle;
  Mosa mosa;  // the MOSA owning the coefficient (receiving for Rx, transmitting for Tx)
};

// Position in the 24-vector: 12·side + 6·angle + index(mosa).
constexpr std::size_t coeff_index(Side s, Angle a, Mosa m) {
  return 12 * static_cast<std::size_t>(s) + 6 * static_cast<std::size_t>(a) + index(m);
}
constexpr CoeffId coeff_id(std::size_t k) {
  return {static_cast<Side>(k / 12), static_cast<Angle>((k / 6) % 2), mosa_at(k % 6)};
}
// The link the coefficient acts in: ij for Rx of MOSA ij, ij for Tx of MOSA ji.
constexpr Mosa link_of(CoeffId c) { return c.side == Side::rx ? c.mosa : distant(c.mosa); }

// "Rx12eta", "Tx31phi", …
std::string coeff_name(std::size_t k);
// Inverse of coeff_name; throws InputError naming the allowed form.
std::size_t coeff_index(std::string_view name);

// Every coefficient equal to `level` [m/rad] (0 allowed).
Coefficients equal_coefficients(double level);
// Uniform in [−a, a] (a ≥ 0) from the stream "analysis/ttl-coefficients/<variant>" of `key`: an
// analysis stream, disjoint from every simulation noise stream, so changing the draw never
// changes the noise.
Coefficients random_coefficients(double a, NoiseKey key, std::string_view variant);
// 24 explicit finite values (InputError otherwise).
Coefficients explicit_coefficients(std::span<const double> values);

}  // namespace ttlsim::inference
