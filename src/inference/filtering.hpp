#pragma once
// Band-pass filtering, crop margins and fit windows (paper App. B: Filtering): Butterworth order 5,
// 15–70 mHz, applied to the readout and to every regressor column alike; the ringing at both ends
// is cropped (1000 s, 750 s with maneuvers). With an explicit fit window [t0, t1] (output time)
// the segment [t0 − margin, t1 + margin] is filtered and then cropped to [t0, t1].
#include <Eigen/Dense>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "dsp/butterworth.hpp"
#include "dsp/lagrange.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::inference {

inline constexpr double margin_default = 1000.0;  // [s] App. B, datasets without maneuvers
inline constexpr double margin_maneuver = 750.0;  // [s] App. B, datasets with maneuvers

struct FitWindow {
  double t0 = 0.0, t1 = 0.0;  // [s] output time, inclusive
};

struct FilterSpec {
  int order = 5;
  double f_low = 15e-3;            // [Hz]
  double f_high = 70e-3;           // [Hz]
  bool zero_phase = true;          // sosfiltfilt (forward-backward); false: one causal pass (sosfilt)
  double margin = margin_default;  // [s] cropped at each end of the filtered segment
  double transient = 0.0;  // [s] closed-loop start-up discarded (from sample 0) before any margin/window
  std::optional<FitWindow> window;
};

// Sample ranges: [filter_first, filter_last) is filtered, [fit_first, fit_last) is kept.
struct Segment {
  std::size_t filter_first = 0, filter_last = 0;
  std::size_t fit_first = 0, fit_last = 0;
  std::size_t fit_size() const { return fit_last - fit_first; }
};

// Plans the segment for series of n samples at fs whose sample 0 is at output time t_start and
// whose samples `valid` are usable (e.g. the TDI valid range). Throws InputError when the margins
// leave no data, or the window (with its margins) is not inside the valid data.
Segment plan_segment(const FilterSpec& spec, std::size_t n, double fs, double t_start, dsp::ValidRange valid);

// An SOS filter applied zero-phase (scipy sosfiltfilt) or in one causal pass (scipy sosfilt).
class Filter {
 public:
  Filter(dsp::Sos sos, bool zero_phase) : sos_(std::move(sos)), zero_phase_(zero_phase) {}
  // x[filter_first, filter_last) filtered, then cropped to [fit_first, fit_last) into out
  // (out.size() == s.fit_size()).
  void apply(std::span<const double> x, const Segment& s, std::span<double> out) const;
  std::vector<double> apply(std::span<const double> x, const Segment& s) const;
  // The same for several series at once (out[i] for x[i]; same values as one call each, faster:
  // dsp::sosfiltfilt runs four series side by side).
  void apply(std::span<const std::span<const double>> x, const Segment& s,
             std::span<const std::span<double>> out) const;
  const dsp::Sos& sos() const { return sos_; }
  bool zero_phase() const { return zero_phase_; }

 private:
  dsp::Sos sos_;
  bool zero_phase_;
};

// The App. B band-pass of spec at fs (InputError for bad orders or band edges).
Filter band_pass(const FilterSpec& spec, double fs);
// Butterworth low-pass (used for the TTL subtraction residual).
Filter low_pass(int order, double f_cut, double fs, bool zero_phase);

// TDI channel basis of the stacked vectors: X, Y, Z or the orthogonal A, E, T.
enum class Basis { xyz, aet };

// Samples valid in every series.
dsp::ValidRange common_valid(std::span<const tdi::Michelson> m);

// The three channels filtered and cropped, stacked as one 3N vector (first channel first).
Eigen::VectorXd stack(const tdi::Michelson& m, const Filter& f, const Segment& s, Basis b = Basis::xyz);
// Columns stacked the same way: a 3N × cols.size() matrix.
Eigen::MatrixXd stack_columns(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s,
                              Basis b = Basis::xyz);
// The same into columns first_col … of an existing 3N-row matrix (so the TDI outputs can be freed
// group by group while the matrix fills).
void stack_columns_into(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s, Basis b,
                        Eigen::MatrixXd& a, Eigen::Index first_col);

}  // namespace ttlsim::inference
