#include "dsp/fir_design.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace ttlsim::dsp {

double bessel_i0(double x) {
  // I0(x) = sum_k ((x/2)^k / k!)^2; terms are positive, so the sum is accurate to rounding.
  const double q = x * x / 4.0;
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 500; ++k) {
    term *= q / (static_cast<double>(k) * static_cast<double>(k));
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

KaiserOrder kaiser_order(double attenuation_db, double transition_width_hz, double fs) {
  const double a = std::abs(attenuation_db);
  if (!(a >= 8.0) || !std::isfinite(a)) {
    throw InputError("kaiser_order: attenuation = " + std::to_string(attenuation_db) +
                     " dB, allowed >= 8 dB (Kaiser's formula)");
  }
  if (!(fs > 0.0) || !(transition_width_hz > 0.0 && transition_width_hz < fs / 2.0)) {
    throw InputError("kaiser_order: transition width = " + std::to_string(transition_width_hz) +
                     " Hz, allowed (0, fs/2) with fs = " + std::to_string(fs) + " Hz > 0");
  }
  // scipy kaiser_beta
  double beta = 0.0;
  if (a > 50.0) {
    beta = 0.1102 * (a - 8.7);
  } else if (a > 21.0) {
    beta = 0.5842 * std::pow(a - 21.0, 0.4) + 0.07886 * (a - 21.0);
  }
  // Kaiser's formula gives the order; +1 for the number of taps. Width normalised to Nyquist.
  const double width = transition_width_hz / (0.5 * fs);
  const double numtaps = (a - 7.95) / 2.285 / (std::numbers::pi * width) + 1.0;
  return {static_cast<std::size_t>(std::ceil(numtaps)), beta};
}

std::vector<double> firwin_kaiser(std::size_t numtaps, double cutoff_hz, double beta, double fs) {
  if (numtaps < 1) throw InputError("firwin_kaiser: numtaps = 0, must be >= 1");
  if (!(fs > 0.0) || !(cutoff_hz > 0.0 && cutoff_hz < fs / 2.0)) {
    throw InputError("firwin_kaiser: cutoff = " + std::to_string(cutoff_hz) +
                     " Hz, allowed (0, fs/2) with fs = " + std::to_string(fs) + " Hz > 0");
  }
  const double c = cutoff_hz / (0.5 * fs);  // normalised to Nyquist, as in firwin
  const double alpha = 0.5 * static_cast<double>(numtaps - 1);
  const double i0b = bessel_i0(beta);
  std::vector<double> h(numtaps);
  double sum = 0.0;
  for (std::size_t n = 0; n < numtaps; ++n) {
    const double m = static_cast<double>(n) - alpha;
    const double arg = c * m;
    const double sinc = arg == 0.0 ? 1.0 : std::sin(std::numbers::pi * arg) / (std::numbers::pi * arg);
    // Symmetric Kaiser window (scipy windows.kaiser, sym=True).
    const double r = numtaps > 1 ? m / alpha : 0.0;
    const double w = bessel_i0(beta * std::sqrt(1.0 - r * r)) / i0b;
    h[n] = c * sinc * w;
    sum += h[n];
  }
  for (double& v : h) v /= sum;  // unit gain at DC (firwin scale=True for a lowpass)
  return h;
}

std::vector<double> kaiser_lowpass(double attenuation_db, double f_pass, double f_stop, double fs) {
  if (!(fs > 0.0) || !std::isfinite(fs)) {
    throw InputError("kaiser_lowpass: fs = " + std::to_string(fs) + " Hz, must be finite and > 0");
  }
  if (!(f_pass > 0.0 && f_pass < f_stop && f_stop <= fs / 2.0)) {
    throw InputError("kaiser_lowpass: pass/stop = " + std::to_string(f_pass) + "/" + std::to_string(f_stop) +
                     " Hz, allowed 0 < pass < stop <= fs/2 = " + std::to_string(fs / 2.0) + " Hz");
  }
  const KaiserOrder k = kaiser_order(attenuation_db, f_stop - f_pass, fs);
  return firwin_kaiser(k.numtaps, 0.5 * (f_pass + f_stop), k.beta, fs);
}

}  // namespace ttlsim::dsp
