#pragma once
// Delay operators on frequency data (paper: Methods: TDI; docs/architecture.md, Conventions).
//
// D_ij x(t) = x(t − τ_ij(t)): light received at i, emitted by j. On frequency data the derivative
// of the delayed phase adds a Doppler factor: Ḋ_ij x(t) = (1 − τ̇_ij(t))·x(t − τ_ij(t)).
// A chain Ḋ_{a b c …} = Ḋ_a Ḋ_b Ḋ_c … applies the rightmost operator first, so each later link is
// evaluated at the already shifted time:
//   s_0 = 0,  s_{m+1} = s_m − τ_{ℓ_m}(t + s_m),   Ḋ_chain x(t) = Π_m (1 − τ̇_{ℓ_m}(t + s_m))·x(t + s_M).
// The Doppler factor is the exact product (the time derivative of t + s_M), not 1 − Σ τ̇.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/indexing.hpp"
#include "dsp/lagrange.hpp"

namespace ttlsim::tdi {

// Per-link light travel times τ_ij(t_k) [s] and their rates τ̇_ij(t_k) [s/s], on the grid of the
// data they delay (t_k = t0 + k/fs; t0 does not enter TDI).
struct Delays {
  PerMosa<std::vector<double>> tau;
  PerMosa<std::vector<double>> tau_dot;
  double fs = 4.0;  // [Hz]
  // Number of samples; throws std::invalid_argument unless all twelve series have this length,
  // fs > 0 and every value is finite.
  std::size_t size() const;
};

struct Options {
  int data_order = dsp::lagrange_order_data;    // Lagrange order for the data (odd)
  int delay_order = dsp::lagrange_order_delay;  // Lagrange order for τ, τ̇ at shifted times (odd)
  bool doppler = true;  // frequency data: Ḋ (with 1 − τ̇); false: plain D (phase data)
};

// Every sample (the default valid range of an input).
inline constexpr dsp::ValidRange all_samples{0, std::numeric_limits<std::size_t>::max()};

// Delay chain: links applied as Ḋ_{chain[0]} Ḋ_{chain[1]} … (chain[0] outermost). Empty = identity.
using Chain = std::vector<Mosa>;
// Chain from the paper's index string: "13121" → {13, 31, 12, 21}; "" → identity. Throws
// std::invalid_argument for a string that is not a walk between distinct spacecraft 1–3.
Chain chain(std::string_view indices);
// The index string of a chain ("13121"); "" for the identity.
std::string chain_name(const Chain& c);

// Total shift s_k = s_M(t_k) [s] and Doppler factor of a chain at every sample, with the samples
// where every interpolated delay had a full stencil. The functions below check the delays'
// lengths only, not their finiteness (Delays::size(), once per set of delays). Outside `valid` the shift
// holds the nearest valid value (so it stays smooth) and the values must not be used.
struct ChainShift {
  std::vector<double> shift;
  std::vector<double> doppler;
  dsp::ValidRange valid;
};
ChainShift chain_shift(const Delays& d, const Chain& c, const Options& opt = {});
// Extend a chain's shift by one more (innermost) link: Ḋ_{c ℓ} from Ḋ_c.
ChainShift extend(const Delays& d, const ChainShift& c, Mosa link, const Options& opt = {});
// The same into caller-provided series of the delays' length: the one-link chain Ḋ_ℓ, and the
// extension of (shift, doppler, valid) by ℓ. Both return the valid range of the result.
dsp::ValidRange first_link_into(const Delays& d, Mosa link, std::span<double> shift,
                                std::span<double> doppler, const Options& opt = {});
dsp::ValidRange extend_into(const Delays& d, std::span<const double> shift, std::span<const double> doppler,
                            dsp::ValidRange valid, Mosa link, std::span<double> shift_out,
                            std::span<double> doppler_out, const Options& opt = {});

// Ḋ_chain x for one series x on the delays' grid (valid: samples unaffected by edges).
dsp::Shifted doppler_delay(const Delays& d, const Chain& c, std::span<const double> x,
                           const Options& opt = {});

}  // namespace ttlsim::tdi
