#include "dsp/windows.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace ttlsim::dsp {
namespace {

// Cosine-sum coefficients c_j of w = sum_j c_j cos(j z) (HRS 2002, Appendix C).
std::array<double, 4> coefficients(Window w) {
  switch (w) {
    case Window::nuttall4:
      return {0.3125, -0.46875, 0.1875, -0.03125};
    case Window::nuttall4c:
      return {0.3635819, -0.4891775, 0.1365995, -0.0106411};
    case Window::hann:
      return {0.5, -0.5, 0.0, 0.0};
  }
  return {};
}

}  // namespace

std::vector<double> window(Window w, std::size_t n) {
  if (n == 0) throw InputError("window: length = 0, must be >= 1");
  const auto c = coefficients(w);
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double z = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    out[k] = c[0] + c[1] * std::cos(z) + c[2] * std::cos(2.0 * z) + c[3] * std::cos(3.0 * z);
  }
  return out;
}

double recommended_overlap(Window w) {
  switch (w) {
    case Window::nuttall4:
      return 0.705;
    case Window::nuttall4c:
      return 0.656;
    case Window::hann:
      return 0.5;
  }
  return 0.5;
}

std::string window_name(Window w) {
  switch (w) {
    case Window::nuttall4:
      return "nuttall4";
    case Window::nuttall4c:
      return "nuttall4c";
    case Window::hann:
      return "hann";
  }
  return "?";
}

Window window_from_name(const std::string& name) {
  for (Window w : {Window::nuttall4, Window::nuttall4c, Window::hann}) {
    if (window_name(w) == name) return w;
  }
  throw InputError("window: unknown window '" + name + "', allowed: nuttall4, nuttall4c, hann");
}

}  // namespace ttlsim::dsp
