#pragma once
// Butterworth IIR design as second-order sections, the way scipy.signal.butter(N, Wn, btype,
// fs=fs, output='sos') does it: analog prototype zpk, prewarping, lowpass-to-X transform, bilinear
// transform and zpk2sos 'nearest' pairing. Used for the analysis band-pass (paper App. B:
// Filtering, order 5, 15-70 mHz at 4 Hz).
#include <array>
#include <complex>
#include <vector>

namespace ttlsim::dsp {

// Cascade of biquads; each row is b0 b1 b2 a0 a1 a2 (a0 = 1), exactly like scipy's sos arrays.
struct Sos {
  std::vector<std::array<double, 6>> sections;
};

enum class BandType { lowpass, highpass, bandpass, bandstop };

// Digital Butterworth filter of the given order (>= 1) at sampling frequency fs [Hz].
// cutoffs_hz: one -3 dB frequency for lowpass/highpass, two increasing ones for bandpass/bandstop,
// each in (0, fs/2). Band filters have 2*order poles. Throws InputError on bad arguments.
Sos butterworth(int order, BandType type, std::vector<double> cutoffs_hz, double fs);

// Frequency response H(exp(i 2 pi f / fs)) of the cascade.
std::complex<double> sos_response(const Sos& sos, double f_hz, double fs);

}  // namespace ttlsim::dsp
