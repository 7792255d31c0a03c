#pragma once
// Welch power spectral density (averaged modified periodograms), one-sided density scaling with
// the semantics of scipy.signal.welch(detrend='constant', scaling='density', average='mean'), or
// with each segment's window-weighted mean removed instead (Detrend::window_mean).
#include <cstddef>
#include <mutex>
#include <span>
#include <vector>

#include "dsp/windows.hpp"

namespace ttlsim::dsp {

// Exactly one of nperseg / navg is non-zero.
//  nperseg: segment length in samples.
//  navg:    the LISA 'psd' tool's N_avg: the data set of N samples is subdivided into navg
//           segments, nperseg = floor(N / navg). With overlap the number of averaged segments is
//           larger than navg (see Spectrum::n_segments).
//  overlap: fraction in [0, 1); < 0 means the window's recommended overlap. The overlap in
//           samples is noverlap = floor(overlap * nperseg + 0.5).
// Segments start at k * (nperseg - noverlap), k = 0..K-1, K = floor((N - noverlap) /
// (nperseg - noverlap)); trailing samples that do not fill a segment are not used (as in scipy).
// What is subtracted from each segment before windowing:
//  constant:    the plain mean (scipy's detrend='constant'). The plain mean sees the whole band
//               through the rectangular window's slowly decaying sidelobes, so strong content near
//               Nyquist (TDI's uncancelled aliased laser noise above the ADC passband) leaks into
//               it, and subtracting it puts a spurious line under the window's main lobe (bins
//               0..3 for Nuttall4).
//  window_mean: sum(w x) / sum(w), the mean seen through the window itself: the windowed DC bin
//               is exactly zero and the estimate inherits the window's sidelobe suppression.
enum class Detrend { constant, window_mean };

struct WelchOptions {
  std::size_t nperseg = 0;
  std::size_t navg = 0;
  double overlap = -1;
  Window window = Window::nuttall4;
  Detrend detrend = Detrend::constant;
};

struct Spectrum {
  std::vector<double> f;    // Hz, k fs / nperseg, k = 0..floor(nperseg/2)
  std::vector<double> psd;  // one-sided PSD, [x]^2 / Hz
  std::size_t nperseg = 0;
  std::size_t noverlap = 0;
  std::size_t n_segments = 0;       // number of averaged periodograms
  std::vector<double> asd() const;  // sqrt(psd), [x] / sqrt(Hz)
};

Spectrum welch(std::span<const double> x, double fs, const WelchOptions& options);

// Welch with an explicit window array (nperseg = window.size()) and overlap in samples; the
// building block of welch(), and the scipy call welch(x, fs, window=array, noverlap=noverlap).
Spectrum welch(std::span<const double> x, double fs, std::span<const double> window, std::size_t noverlap,
               Detrend detrend = Detrend::constant);

// The FFTW planner is not thread-safe: every ttlsim module that creates or destroys FFTW plans
// holds this mutex while doing so (executing a plan needs no lock).
std::mutex& fftw_planner_mutex();

}  // namespace ttlsim::dsp
