#pragma once
// Coloured Gaussian noise with a one-sided PSD that is a sum of power laws, generated in streaming
// blocks from counter-based white noise (paper App. A noises; docs/physics-model/noise.md).
//
//   S(f) = a_m4·f⁻⁴ + a_m2·f⁻² + a_0 + a_p2·f²        [quantity²/Hz]
//
// Each non-zero piece is an independent process driven by its own substream of the NoiseStream
// ("white", "f2", "f-2", "f-4"; the initial filter states from "<piece>/init"), so adding or
// removing one piece never changes the others. With ω = 2πf/fs, ρ = exp(−2π f_min/fs) and
// D(f) = (fs/2π)²·[(1 − ρ)² + 4ρ sin²(ω/2)] (≈ f² + f_min² for f ≪ fs), the exact discrete
// one-sided PSDs are
//   white  x = √(a_0·fs/2)·w                                      a_0
//   f²     x_n = (fs/2π)(u_n − u_{n−1}), u white of PSD a_p2      a_p2·(fs/π)²·sin²(ω/2)
//   f⁻²    x_n = ρ x_{n−1} + u_n/fs,    u white of PSD (2π)²a_m2  a_m2 / D(f)
//   f⁻⁴    two such leaky integrators,  u white of PSD (2π)⁴a_m4  a_m4 / D(f)²
// i.e. the continuous target times (sin x/x)^{±2}, x = πf/fs, and (1 + f_min²/f²)^{−1 or −2}:
// within 1 % in PSD for 10·f_min ≤ f ≤ fs/18. Filter states start from their stationary
// distribution, so the output is stationary from the first sample (no start-up transient).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/noise_stream.hpp"

namespace ttlsim {

struct PsdShape {
  double a_m4 = 0.0;  // coefficient of f⁻⁴ [quantity²·Hz³]
  double a_m2 = 0.0;  // coefficient of f⁻² [quantity²·Hz]
  double a_0 = 0.0;   // white level [quantity²/Hz]
  double a_p2 = 0.0;  // coefficient of f² [quantity²/Hz³]

  // One-sided PSD [quantity²/Hz] and ASD [quantity/√Hz] at f > 0.
  double psd(double f) const;
  double asd(double f) const;

  // The shape of factor·x (PSD × factor²), e.g. a velocity turned into a frequency by ν0/c.
  PsdShape scaled(double factor) const;
  // The shape of the sum of two independent noises.
  PsdShape operator+(const PsdShape& other) const;

  // White noise of one-sided ASD `asd`.
  static PsdShape white(double asd);

  // Laser frequency noise [Hz²/Hz]: asd²·[1 + (f_knee/f)⁴] (LISA Instrument),
  // asd = 30 Hz/√Hz in the paper (App. A). ⇒ a_0 = asd², a_m4 = asd²·f_knee⁴.
  static PsdShape laser(double asd, double f_knee = 2e-3);

  // A displacement noise of ASD x_asd·√(1 + (f_knee/f)⁴) [m/√Hz] in frequency units [Hz²/Hz]:
  // the derivative of ν0·x/c, ASD ν0·(2πf/c)·x_asd·√(1 + (f_knee/f)⁴)
  // ⇒ a_p2 = (2πν0·x_asd/c)², a_m2 = a_p2·f_knee⁴. Paper App. A: OMS ISI 6.35, TMI 1.42,
  // RFI 3.32 pm/√Hz; backlink 3 pm/√Hz, all with the 1/f² (ASD) slope below 2 mHz.
  static PsdShape displacement_frequency(double x_asd, double f_knee = 2e-3);
  static PsdShape oms_frequency(double x_asd, double f_knee = 2e-3);
  static PsdShape backlink_frequency(double x_asd, double f_knee = 2e-3);

  // Test-mass acceleration noise of ASD acc_asd·√(1 + (f_knee/f)²)·√(1 + (f/f_break)⁴) [m/s²/√Hz]
  // (paper App. A: 2.4 fm/s²/√Hz, 1/f below 0.4 mHz; the f_break relaxation is LISA
  // Instrument's) as a velocity [(m/s)²/Hz], ASD divided by 2πf. With b = (acc_asd/2π)²:
  // S_v = b·[f_knee²·f⁻⁴ + f⁻² + f_knee²/f_break⁴ + f²/f_break⁴].
  static PsdShape test_mass_velocity(double acc_asd, double f_knee = 0.4e-3, double f_break = 8e-3);
  // The same velocity as a single-pass Doppler frequency ν0·v/c [Hz²/Hz]. The TMI sees the test
  // mass twice (reflection): its beatnote term is (2ν0/c)·v, i.e. test_mass_velocity().scaled(2ν0/c).
  static PsdShape test_mass_frequency(double acc_asd, double f_knee = 0.4e-3, double f_break = 8e-3);
};

class ShapedNoise {
 public:
  // Throws InputError unless fs > 0, 0 < f_min < fs/2 and every coefficient is ≥ 0 and finite.
  ShapedNoise(const NoiseStream& stream, const PsdShape& shape, double fs, double f_min = 1e-5);

  // Writes the next out.size() samples. Successive calls continue one realization: the samples
  // are the same whatever the block sizes.
  void generate(std::span<double> out);

  // Exact one-sided PSD of the generated discrete-time process at 0 < f ≤ fs/2 (see above).
  double discrete_psd(double f) const;

  // Number of samples generated so far.
  std::uint64_t position() const { return position_; }

 private:
  struct Piece {
    NoiseStream stream;
    double sigma = 0.0;  // standard deviation of the driving white noise u
  };
  void add_chunk(std::span<double> out);

  PsdShape shape_;
  double fs_;
  double f_min_;
  double rho_;  // pole of the leaky integrators, exp(−2π f_min/fs)
  std::uint64_t position_ = 0;
  std::optional<Piece> white_, f2_, fm2_, fm4_;  // absent when the coefficient is 0
  double f2_prev_ = 0.0;                         // u_{n−1} of the f² piece
  double fm2_x_ = 0.0;                           // x_{n−1} of the f⁻² integrator
  double fm4_v_ = 0.0, fm4_x_ = 0.0;             // states of the two f⁻⁴ integrators
  std::vector<double> scratch_;
};

}  // namespace ttlsim
