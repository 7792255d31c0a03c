#pragma once
// Streaming decimating FIR filter: the ADC of the simulation (anti-aliasing + decimation
// 16 Hz -> 4 Hz), applied with the same taps to every channel so TDI stays consistent.
#include <cstdint>
#include <span>
#include <vector>

namespace ttlsim::dsp {

// Causal FIR followed by keeping every factor-th sample:
//   y[k] = sum_{m=0}^{L-1} h[m] x[k factor - m],  x[n < 0] = 0 (zero history at start),
// so output k is the filtered input at sample k*factor; only the kept outputs are computed, and a
// linear-phase (symmetric) filter pairs the samples that share a tap. The result does not depend on
// how the input is split into blocks (bit-identical: the sum is always evaluated in the same order,
// whether an output is computed alone or four at a time in vector lanes).
class DecimatingFir {
 public:
  DecimatingFir(std::vector<double> taps, int factor);

  // Consumes a block of input samples and returns the outputs that became available.
  std::vector<double> push(std::span<const double> block);
  // The same, appending the outputs to `out`.
  void push(std::span<const double> block, std::vector<double>& out);

  // Group delay of a linear-phase (symmetric) filter, (L - 1) / 2 input samples, in seconds.
  double delay_seconds(double fs_in) const;

  void reset();
  int factor() const { return factor_; }
  const std::vector<double>& taps() const { return taps_; }

 private:
  // Σ_m h[m]·window[L−1−m] over a window of L contiguous inputs.
  double output(const double* window) const;
  // The same for the four windows starting at polyphase rows r … r + 3 (see phase_), into y[0..3].
  void output4(std::size_t r, double* y) const;
  // Splits work_[first …] into the factor polyphase rows of phase_.
  void split_phases(std::size_t first);

  std::vector<double> taps_;
  std::vector<double> reversed_;  // taps in reverse order: a dot product over contiguous input
  int factor_;
  std::vector<double> history_;  // the last L - 1 input samples
  std::vector<double> work_;     // history + block of the current push
  // Polyphase copy of work_ from the first output's window on: phase_[p·stride_ + r] holds
  // work_[first + factor·r + p], so input j of the windows of four consecutive outputs is four
  // contiguous values at phase_ + offset_[j] + r.
  std::vector<double> phase_;
  std::size_t stride_ = 0;
  std::vector<std::size_t> offset_;  // offset_[j] = (j mod factor)·stride_ + j div factor
  bool symmetric_ = false;           // h[m] == h[L−1−m] exactly (linear phase): paired evaluation
  std::uint64_t consumed_ = 0;       // input samples pushed so far
};

}  // namespace ttlsim::dsp
