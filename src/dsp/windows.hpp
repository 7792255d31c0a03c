#pragma once
// Spectral windows of Heinzel, Ruediger & Schilling (2002), "Spectrum and spectral density
// estimation by the DFT", in the periodic (DFT-even) form w[k], z = 2 pi k / n, k = 0..n-1 — the
// form scipy's get_window returns by default and the right one for DFT-based spectral estimates.
#include <cstddef>
#include <string>
#include <vector>

namespace ttlsim::dsp {

enum class Window {
  nuttall4,   // HRS "Nuttall4": 0.3125 - 0.46875 cos z + 0.1875 cos 2z - 0.03125 cos 3z (LISA 'psd' default)
  nuttall4c,  // HRS "Nuttall4c" = scipy.signal.windows.nuttall
  hann,
};

std::vector<double> window(Window w, std::size_t n);

// Recommended overlap fraction (HRS 2002, Table/appendix "ROV"): Nuttall4 0.705, Nuttall4c 0.656,
// Hann 0.5.
double recommended_overlap(Window w);

// "nuttall4", "nuttall4c", "hann" (for command lines and config files).
std::string window_name(Window w);
// Inverse of window_name; throws InputError naming the allowed values.
Window window_from_name(const std::string& name);

}  // namespace ttlsim::dsp
