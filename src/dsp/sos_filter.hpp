#pragma once
// Filtering with second-order sections: causal streaming (scipy sosfilt, direct form II
// transposed) and zero-phase forward-backward filtering with scipy sosfiltfilt semantics
// (paper App. B: Filtering).
#include <array>
#include <span>
#include <vector>

#include "dsp/butterworth.hpp"

namespace ttlsim::dsp {

// Causal SOS filter that keeps its state between calls, so a long series can be filtered in
// blocks with the same result as in one go.
class SosFilter {
 public:
  explicit SosFilter(Sos sos);  // zero initial state
  // Filters the block in place, continuing from the current state.
  void process(std::span<double> inout);
  // Sets the state to the steady state of a constant input x0 (scipy sosfilt_zi(sos) * x0).
  void set_steady_state(double x0);
  void reset();
  const Sos& sos() const { return sos_; }

 private:
  Sos sos_;
  std::vector<std::array<double, 2>> state_;
};

// scipy sosfilt(sos, x) from zero initial conditions.
std::vector<double> sosfilt(const Sos& sos, std::span<const double> x);

// scipy sosfilt_zi: per-section state of the step response's steady state (unit input).
std::vector<std::array<double, 2>> sosfilt_zi(const Sos& sos);

// Default pad length of scipy sosfiltfilt:
// 3 * (2 * n_sections + 1 - min(#zero b2, #zero a2)).
std::size_t sosfiltfilt_padlen(const Sos& sos);

// scipy sosfiltfilt(sos, x) with padtype 'odd' and the default pad length: odd extension of
// padlen samples at both ends, forward pass from sosfilt_zi scaled by the first padded sample,
// backward pass from sosfilt_zi scaled by the last forward output, then the padding is removed.
// Throws InputError if x.size() <= padlen (the same condition as scipy). Runs the multi-series
// version below with one series.
std::vector<double> sosfiltfilt(const Sos& sos, std::span<const double> x);

// sosfiltfilt of several series of one length n at once, cropped:
//   out[i][k] = sosfiltfilt(sos, x[i])[offset + k]   for k < out[i].size() (offset + size ≤ n).
// Bit-identical to a scalar SosFilter forward-backward pass per series: four series run side by
// side in vector lanes (plain SSE2 pairs, no FMA), each lane with exactly scipy's operation order;
// the lanes only hide the latency of the recursion. Throws InputError for mismatched lengths or n <= padlen.
void sosfiltfilt(const Sos& sos, std::span<const std::span<const double>> x, std::size_t offset,
                 std::span<const std::span<double>> out);

}  // namespace ttlsim::dsp
