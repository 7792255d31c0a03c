#include "dsp/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace ttlsim::dsp {
namespace {

using cplx = std::complex<double>;

struct Zpk {
  std::vector<cplx> z, p;
  double k = 1.0;
};

// Analog Butterworth prototype (scipy buttap): poles -exp(i pi m / (2N)), m = -N+1, -N+3, ..., N-1.
Zpk buttap(int n) {
  Zpk a;
  for (int m = -n + 1; m < n; m += 2) {
    a.p.push_back(-std::exp(cplx(0.0, std::numbers::pi * m / (2.0 * n))));
  }
  return a;
}

cplx prod_neg(const std::vector<cplx>& v) {
  cplx r = 1.0;
  for (const cplx& x : v) r *= -x;
  return r;
}

// scipy lp2lp_zpk
Zpk lp2lp(const Zpk& a, double wo) {
  Zpk r;
  for (const cplx& z : a.z) r.z.push_back(wo * z);
  for (const cplx& p : a.p) r.p.push_back(wo * p);
  r.k = a.k * std::pow(wo, static_cast<double>(a.p.size() - a.z.size()));
  return r;
}

// scipy lp2hp_zpk
Zpk lp2hp(const Zpk& a, double wo) {
  Zpk r;
  for (const cplx& z : a.z) r.z.push_back(wo / z);
  for (const cplx& p : a.p) r.p.push_back(wo / p);
  r.z.resize(r.z.size() + (a.p.size() - a.z.size()), 0.0);
  r.k = a.k * (prod_neg(a.z) / prod_neg(a.p)).real();
  return r;
}

// scipy lp2bp_zpk
Zpk lp2bp(const Zpk& a, double wo, double bw) {
  Zpk r;
  auto split = [&](const std::vector<cplx>& in, std::vector<cplx>& out) {
    std::vector<cplx> lo;
    for (const cplx& x : in) lo.push_back(x * bw / 2.0);
    for (const cplx& x : lo) out.push_back(x + std::sqrt(x * x - wo * wo));
    for (const cplx& x : lo) out.push_back(x - std::sqrt(x * x - wo * wo));
  };
  split(a.z, r.z);
  split(a.p, r.p);
  r.z.resize(r.z.size() + (a.p.size() - a.z.size()), 0.0);
  r.k = a.k * std::pow(bw, static_cast<double>(a.p.size() - a.z.size()));
  return r;
}

// scipy lp2bs_zpk
Zpk lp2bs(const Zpk& a, double wo, double bw) {
  Zpk r;
  auto split = [&](const std::vector<cplx>& in, std::vector<cplx>& out) {
    std::vector<cplx> hi;
    for (const cplx& x : in) hi.push_back((bw / 2.0) / x);
    for (const cplx& x : hi) out.push_back(x + std::sqrt(x * x - wo * wo));
    for (const cplx& x : hi) out.push_back(x - std::sqrt(x * x - wo * wo));
  };
  split(a.z, r.z);
  split(a.p, r.p);
  const std::size_t degree = a.p.size() - a.z.size();
  r.z.insert(r.z.end(), degree, cplx(0.0, wo));
  r.z.insert(r.z.end(), degree, cplx(0.0, -wo));
  r.k = a.k * (prod_neg(a.z) / prod_neg(a.p)).real();
  return r;
}

// scipy bilinear_zpk
Zpk bilinear(const Zpk& a, double fs) {
  const double fs2 = 2.0 * fs;
  Zpk r;
  cplx num = 1.0, den = 1.0;
  for (const cplx& z : a.z) {
    r.z.push_back((fs2 + z) / (fs2 - z));
    num *= fs2 - z;
  }
  for (const cplx& p : a.p) {
    r.p.push_back((fs2 + p) / (fs2 - p));
    den *= fs2 - p;
  }
  r.z.resize(r.z.size() + (a.p.size() - a.z.size()), -1.0);
  r.k = a.k * (num / den).real();
  return r;
}

// scipy _cplxreal followed by concatenation: one member (positive imaginary part, averaged with
// its conjugate) of each complex pair, sorted by real part, then the real values.
std::vector<cplx> cplxreal(std::vector<cplx> z) {
  if (z.empty()) return z;
  const double tol = 100.0 * std::numeric_limits<double>::epsilon();
  std::stable_sort(z.begin(), z.end(), [](const cplx& a, const cplx& b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return std::abs(a.imag()) < std::abs(b.imag());
  });
  std::vector<cplx> zr, zp, zn;
  for (const cplx& x : z) {
    if (std::abs(x.imag()) <= tol * std::abs(x)) {
      zr.emplace_back(x.real(), 0.0);
    } else if (x.imag() > 0) {
      zp.push_back(x);
    } else {
      zn.push_back(x);
    }
  }
  if (zp.size() != zn.size()) throw NumericalError("butterworth: complex root without conjugate");
  // Runs of (nearly) equal real part are sorted by |imag|.
  std::size_t start = 0;
  while (start < zp.size()) {
    std::size_t stop = start + 1;
    while (stop < zp.size() && zp[stop].real() - zp[stop - 1].real() <= tol * std::abs(zp[stop - 1])) {
      ++stop;
    }
    auto by_imag = [](const cplx& a, const cplx& b) { return std::abs(a.imag()) < std::abs(b.imag()); };
    std::stable_sort(zp.begin() + start, zp.begin() + stop, by_imag);
    std::stable_sort(zn.begin() + start, zn.begin() + stop, by_imag);
    start = stop;
  }
  std::vector<cplx> out;
  for (std::size_t i = 0; i < zp.size(); ++i) {
    if (std::abs(zp[i] - std::conj(zn[i])) > tol * std::abs(zn[i])) {
      throw NumericalError("butterworth: complex root without conjugate");
    }
    out.push_back((zp[i] + std::conj(zn[i])) / 2.0);
  }
  out.insert(out.end(), zr.begin(), zr.end());
  return out;
}

bool is_real(const cplx& x) { return x.imag() == 0.0; }

enum class Which { real, complex, any };

// scipy _nearest_real_complex_idx: index of the element of `from` nearest to `to` of the given kind.
std::size_t nearest(const std::vector<cplx>& from, const cplx& to, Which which) {
  std::vector<std::size_t> order(from.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(from[a] - to) < std::abs(from[b] - to);
  });
  for (std::size_t i : order) {
    if (which == Which::any || (which == Which::real) == is_real(from[i])) return i;
  }
  throw NumericalError("butterworth: no zero of the requested kind left to pair");
}

// Digital "worst" pole: the one closest to the unit circle.
std::size_t idx_worst(const std::vector<cplx>& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (std::abs(1.0 - std::abs(p[i])) < std::abs(1.0 - std::abs(p[best]))) best = i;
  }
  return best;
}

// Section from up to two zeros and two poles (scipy _single_zpksos: coefficients right-aligned).
std::array<double, 6> single_section(const std::vector<cplx>& z, const std::vector<cplx>& p) {
  auto poly = [](const std::vector<cplx>& r) {
    // Monic polynomial with roots r, highest power first, right-aligned into 3 slots.
    std::array<double, 3> c{0.0, 0.0, 0.0};
    if (r.size() == 0) {
      c = {0.0, 0.0, 1.0};
    } else if (r.size() == 1) {
      c = {0.0, 1.0, -r[0].real()};
    } else {
      c = {1.0, (-(r[0] + r[1])).real(), (r[0] * r[1]).real()};
    }
    return c;
  };
  const auto b = poly(z);
  const auto a = poly(p);
  return {b[0], b[1], b[2], a[0], a[1], a[2]};
}

cplx take(std::vector<cplx>& v, std::size_t i) {
  const cplx x = v[i];
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  return x;
}

std::size_t count_real(const std::vector<cplx>& v) {
  return static_cast<std::size_t>(std::count_if(v.begin(), v.end(), is_real));
}

// scipy zpk2sos with pairing='nearest' (the default for digital filters).
Sos zpk2sos(Zpk f) {
  Sos sos;
  if (f.z.empty() && f.p.empty()) {
    sos.sections.push_back({f.k, 0.0, 0.0, 1.0, 0.0, 0.0});
    return sos;
  }
  if (f.z.size() < f.p.size()) f.z.resize(f.p.size(), 0.0);
  if (f.p.size() < f.z.size()) f.p.resize(f.z.size(), 0.0);
  const std::size_t n_sections = (f.p.size() + 1) / 2;
  if (f.p.size() % 2 == 1) {
    f.p.push_back(0.0);
    f.z.push_back(0.0);
  }
  std::vector<cplx> z = cplxreal(f.z);
  std::vector<cplx> p = cplxreal(f.p);
  sos.sections.resize(n_sections);
  for (std::size_t si = n_sections; si-- > 0;) {
    const cplx p1 = take(p, idx_worst(p));
    if (is_real(p1) && count_real(p) == 0) {
      // Last remaining real pole: pair with the nearest real zero.
      const cplx z1 = take(z, nearest(z, p1, Which::real));
      sos.sections[si] = single_section({z1, 0.0}, {p1, 0.0});
    } else if (p.size() + 1 == z.size() && !is_real(p1) && count_real(p) == 1 && count_real(z) == 1) {
      // One real pole and one real zero left: the complex pole must take a complex zero.
      const cplx z1 = take(z, nearest(z, p1, Which::complex));
      sos.sections[si] = single_section({z1, std::conj(z1)}, {p1, std::conj(p1)});
    } else {
      cplx p2;
      if (is_real(p1)) {
        std::vector<std::size_t> real_idx;
        std::vector<cplx> real_p;
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (is_real(p[i])) {
            real_idx.push_back(i);
            real_p.push_back(p[i]);
          }
        }
        p2 = take(p, real_idx[idx_worst(real_p)]);
      } else {
        p2 = std::conj(p1);
      }
      if (!z.empty()) {
        const cplx z1 = take(z, nearest(z, p1, Which::any));
        if (!is_real(z1)) {
          sos.sections[si] = single_section({z1, std::conj(z1)}, {p1, p2});
        } else if (!z.empty()) {
          const cplx z2 = take(z, nearest(z, p1, Which::real));
          sos.sections[si] = single_section({z1, z2}, {p1, p2});
        } else {
          sos.sections[si] = single_section({z1}, {p1, p2});
        }
      } else {
        sos.sections[si] = single_section({}, {p1, p2});
      }
    }
  }
  for (int j = 0; j < 3; ++j) sos.sections[0][j] *= f.k;
  return sos;
}

const char* band_name(BandType t) {
  switch (t) {
    case BandType::lowpass:
      return "lowpass";
    case BandType::highpass:
      return "highpass";
    case BandType::bandpass:
      return "bandpass";
    case BandType::bandstop:
      return "bandstop";
  }
  return "?";
}

}  // namespace

Sos butterworth(int order, BandType type, std::vector<double> cutoffs_hz, double fs) {
  if (order < 1 || order > 64) {
    throw InputError("butterworth: order = " + std::to_string(order) + ", allowed 1..64");
  }
  if (!(fs > 0.0) || !std::isfinite(fs)) {
    throw InputError("butterworth: fs = " + std::to_string(fs) + " Hz, must be finite and > 0");
  }
  const bool band = type == BandType::bandpass || type == BandType::bandstop;
  const std::size_t want = band ? 2 : 1;
  if (cutoffs_hz.size() != want) {
    throw InputError(std::string("butterworth: a ") + band_name(type) + " needs " + std::to_string(want) +
                     " cutoff frequencies, got " + std::to_string(cutoffs_hz.size()));
  }
  for (double c : cutoffs_hz) {
    if (!(c > 0.0 && c < fs / 2.0)) {
      throw InputError("butterworth: cutoff = " + std::to_string(c) +
                       " Hz, allowed (0, fs/2 = " + std::to_string(fs / 2.0) + ") Hz");
    }
  }
  if (band && !(cutoffs_hz[0] < cutoffs_hz[1])) {
    throw InputError("butterworth: band edges must increase, got [" + std::to_string(cutoffs_hz[0]) + ", " +
                     std::to_string(cutoffs_hz[1]) + "] Hz");
  }
  // scipy normalises to the Nyquist frequency and designs at fs = 2 (prewarp 2*fs*tan(pi*Wn/fs)).
  const double fs_design = 2.0;
  std::vector<double> warped;
  for (double c : cutoffs_hz) {
    const double wn = 2.0 * c / fs;
    warped.push_back(2.0 * fs_design * std::tan(std::numbers::pi * wn / fs_design));
  }
  const Zpk proto = buttap(order);
  Zpk analog;
  switch (type) {
    case BandType::lowpass:
      analog = lp2lp(proto, warped[0]);
      break;
    case BandType::highpass:
      analog = lp2hp(proto, warped[0]);
      break;
    case BandType::bandpass:
      analog = lp2bp(proto, std::sqrt(warped[0] * warped[1]), warped[1] - warped[0]);
      break;
    case BandType::bandstop:
      analog = lp2bs(proto, std::sqrt(warped[0] * warped[1]), warped[1] - warped[0]);
      break;
  }
  return zpk2sos(bilinear(analog, fs_design));
}

std::complex<double> sos_response(const Sos& sos, double f_hz, double fs) {
  const cplx zi = std::exp(cplx(0.0, -2.0 * std::numbers::pi * f_hz / fs));  // z^-1
  cplx h = 1.0;
  for (const auto& s : sos.sections) {
    h *= (s[0] + zi * (s[1] + zi * s[2])) / (s[3] + zi * (s[4] + zi * s[5]));
  }
  return h;
}

}  // namespace ttlsim::dsp
