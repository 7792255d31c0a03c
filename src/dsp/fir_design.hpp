#pragma once
// Kaiser-window FIR lowpass design, the way scipy's kaiserord + firwin do it. Used for the ADC
// anti-aliasing filter (LISA Instrument default: 240 dB, pass 1.1 Hz, stop 2.9 Hz at 16 Hz).
#include <cstddef>
#include <vector>

namespace ttlsim::dsp {

struct KaiserOrder {
  std::size_t numtaps;
  double beta;
};

// scipy kaiserord: Kaiser's empirical formulas for the window shape beta (kaiser_beta) and the
// number of taps for a stopband attenuation [dB] and transition width [Hz] at fs [Hz].
KaiserOrder kaiser_order(double attenuation_db, double transition_width_hz, double fs);

// scipy firwin(numtaps, cutoff_hz, window=('kaiser', beta), fs=fs): windowed ideal lowpass
// (sinc), symmetric (linear phase), scaled to unit gain at DC.
std::vector<double> firwin_kaiser(std::size_t numtaps, double cutoff_hz, double beta, double fs);

// kaiser_order(attenuation_db, f_stop - f_pass, fs) followed by
// firwin_kaiser(numtaps, (f_pass + f_stop) / 2, beta, fs). Throws InputError on bad arguments.
std::vector<double> kaiser_lowpass(double attenuation_db, double f_pass, double f_stop, double fs);

// Modified Bessel function of the first kind, order 0 (power series; all terms positive).
double bessel_i0(double x);

}  // namespace ttlsim::dsp
