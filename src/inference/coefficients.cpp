#include "inference/coefficients.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ttlsim::inference {

std::string coeff_name(std::size_t k) {
  if (k >= n_coeff) throw InputError("coeff_name: index " + std::to_string(k) + " not in [0, 24)");
  const CoeffId c = coeff_id(k);
  return std::string(c.side == Side::rx ? "Rx" : "Tx") + std::string(name(c.mosa)) +
         (c.angle == Angle::eta ? "eta" : "phi");
}

std::size_t coeff_index(std::string_view s) {
  for (std::size_t k = 0; k < n_coeff; ++k)
    if (coeff_name(k) == s) return k;
  throw InputError("unknown TTL coefficient name '" + std::string(s) +
                   "': allowed are (Rx|Tx)(12|13|23|21|31|32)(eta|phi)");
}

Coefficients equal_coefficients(double level) {
  if (!std::isfinite(level)) throw InputError("ttl.level: must be finite");
  Coefficients c;
  c.fill(level);
  return c;
}

Coefficients random_coefficients(double a, NoiseKey key, std::string_view variant) {
  if (!(a >= 0.0) || !std::isfinite(a))
    throw InputError("ttl.level (random amplitude): must be finite and >= 0");
  NoiseStream s(key, "analysis/ttl-coefficients/" + std::string(variant));
  Coefficients c;
  for (double& v : c) v = a * (2.0 * s.uniform() - 1.0);
  return c;
}

Coefficients explicit_coefficients(std::span<const double> values) {
  if (values.size() != n_coeff)
    throw InputError("ttl.coefficients: expected 24 values, got " + std::to_string(values.size()));
  Coefficients c;
  for (std::size_t k = 0; k < n_coeff; ++k) {
    if (!std::isfinite(values[k]))
      throw InputError("ttl.coefficients[" + std::to_string(k) + "]: not finite");
    c[k] = values[k];
  }
  return c;
}

}  // namespace ttlsim::inference
