#pragma once
// Centred Lagrange fractional-delay interpolation (PyTDI conventions:
// odd order, 31 for data, 5 for the delays themselves).
//
// An interpolator of odd order N uses the N+1 samples i0 − (N−1)/2 … i0 + (N+1)/2 around the target
// position p = i0 + μ (μ ∈ [0, 1)): the stencil is centred on the interval [i0, i0 + 1] that holds
// the target, and it reproduces every polynomial of degree ≤ N exactly.
//
// Shifts are in seconds, y[k] = x(t_k + s_k): a negative shift is a delay (D x(t) = x(t − τ) is
// the shift s = −τ). Samples whose stencil would leave the data are invalid: the result carries
// the half-open index range [first, last) of valid samples, and every sample outside it is 0 (no
// NaN is ever produced). For shift rates |ds/dt| < 1 the valid samples are contiguous.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ttlsim::dsp {

inline constexpr int lagrange_order_data = 31;  // order for data (as in the public LISA tools)
inline constexpr int lagrange_order_delay = 5;  // order for interpolating the delays themselves

// Half-open range [first, last) of valid sample indices (empty when first ≥ last).
struct ValidRange {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t size() const { return last > first ? last - first : 0; }
  bool empty() const { return size() == 0; }
  bool contains(std::size_t k) const { return k >= first && k < last; }
};
// Samples valid in both ranges.
ValidRange intersect(ValidRange a, ValidRange b);

// Throws std::invalid_argument unless order is odd and ≥ 1.
void check_lagrange_order(int order);

// The order+1 weights of the centred interpolator at fractional offset mu ∈ [0, 1), for the
// samples i0 − (order−1)/2 … i0 + (order+1)/2 (w[j] multiplies sample i0 − (order−1)/2 + j).
void lagrange_weights(int order, double mu, std::span<double> w);
std::vector<double> lagrange_weights(int order, double mu);
// Weights of several offsets at once, transposed for vectorised use: w[j·stride + q] is weight j
// of offset mu[q] (stride ≥ mu.size(), w.size() ≥ (order+1)·stride). Same values as above.
void lagrange_weights_transposed(int order, std::span<const double> mu, std::span<double> w,
                                 std::size_t stride);

// One series to shift and accumulate: y[k] += factor·gain[k]·x(t_k + s_k); x and y point to
// series of the shift's length. With assign, y[k] = 0 + factor·gain[k]·x(t_k + s_k) (the bits of
// adding into a zeroed y) on the accumulated range, where y is then not read (need not be set).
struct ShiftTarget {
  const double* x;
  double* y;
  double factor;
  bool assign = false;
};

// Index of the first stencil sample of output sample k for the shift s [s] at fs.
std::int64_t stencil_start(std::size_t k, double shift_seconds, double fs, int order);

// Valid samples of a shift series s_k [s] at fs for a stencil of `order`: the first contiguous
// run of samples whose stencil lies inside [0, n).
ValidRange shift_valid(std::span<const double> shift_seconds, double fs, int order);

// Accumulate every target for k in range (which must lie inside shift_valid(); std::out_of_range
// otherwise) with the stencils of the shift series. gain holds one factor per sample or is empty
// (1). Each block's weights are computed once and used for all targets, so shifting many series
// by the same shift costs little more than their multiply-adds. Per sample the sum runs over the
// stencil in order, so results do not depend on the block size or the CPU's vector width.
void accumulate_shifted(std::span<const double> shift_seconds, double fs, int order,
                        std::span<const ShiftTarget> targets, std::span<const double> gain, ValidRange range);

// A (time-varying or constant) shift of series of n samples, with its valid range, prepared once
// and applied to any number of series.
class FractionalShift {
 public:
  // shift_seconds[k] = s_k (one per sample); n = shift_seconds.size().
  FractionalShift(double fs, std::vector<double> shift_seconds, int order);
  // The same constant shift s for every one of n samples.
  FractionalShift(std::size_t n, double fs, double shift_seconds, int order);

  std::size_t size() const { return n_; }
  int order() const { return order_; }
  ValidRange valid() const { return valid_; }
  bool constant() const { return shift_.size() == 1; }
  // Index of the first stencil sample of output sample k, and the fractional offset μ ∈ [0, 1).
  std::int64_t start(std::size_t k) const;
  double mu(std::size_t k) const;

  // accumulate_shifted() with this shift, for k in range ∩ valid().
  void accumulate(std::span<const ShiftTarget> targets, std::span<const double> gain, ValidRange range) const;
  // y[k] = x(t_k + s_k) on valid(), 0 elsewhere. x.size() must equal size().
  std::vector<double> apply(std::span<const double> x) const;

 private:
  std::size_t n_;
  double fs_;
  int order_;
  std::vector<double> shift_;  // [s], one per sample or a single constant
  ValidRange valid_;
};

struct Shifted {
  std::vector<double> y;  // x(t_k + s_k) on valid, 0 elsewhere
  ValidRange valid;
};

// y[k] = x(t_k + shift_seconds[k]) for x sampled at fs (shift_seconds.size() == x.size()).
Shifted shift(std::span<const double> x, double fs, std::span<const double> shift_seconds,
              int order = lagrange_order_data);
// y[k] = x(t_k + shift_seconds) (constant shift).
Shifted shift(std::span<const double> x, double fs, double shift_seconds, int order = lagrange_order_data);

}  // namespace ttlsim::dsp
