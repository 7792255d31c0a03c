#include "inference/bias.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dsp/lagrange.hpp"

namespace ttlsim::inference {

AcStats autocorrelation_stats(std::span<const double> x, double tau, double fs) {
  if (!(tau > 0.0) || !(fs > 0.0)) throw InputError("bias: tau and fs must be > 0");
  const std::size_t n = x.size();
  const double need = 8.0 * tau * fs + dsp::lagrange_order_data + 2.0;
  if (double(n) <= 2.0 * need)
    throw InputError("bias: series of " + std::to_string(n) +
                     " samples is too short for lags up to 8 tau = " + std::to_string(8.0 * tau) + " s");
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= double(n);
  std::vector<double> c(n);
  double ss = 0.0;
  for (std::size_t k = 0; k < n; ++k) c[k] = x[k] - mean, ss += c[k] * c[k];
  AcStats s;
  s.var = ss / double(n - 1);
  double* rho[4] = {&s.rho2, &s.rho4, &s.rho6, &s.rho8};
  for (int q = 0; q < 4; ++q) {
    const dsp::Shifted d = dsp::shift(c, fs, -2.0 * (q + 1) * tau);
    double acc = 0.0;
    for (std::size_t k = d.valid.first; k < d.valid.last; ++k) acc += c[k] * d.y[k];
    *rho[q] = s.var > 0.0 ? acc / double(d.valid.size() - 1) / s.var : 0.0;
  }
  return s;
}

AcStats pooled(std::span<const AcStats> s) {
  if (s.empty()) throw InputError("bias: no series to pool");
  AcStats p;
  for (const AcStats& x : s) {
    p.var += x.var;
    p.rho2 += x.var * x.rho2, p.rho4 += x.var * x.rho4, p.rho6 += x.var * x.rho6, p.rho8 += x.var * x.rho8;
  }
  if (p.var > 0.0) p.rho2 /= p.var, p.rho4 /= p.var, p.rho6 /= p.var, p.rho8 /= p.var;
  p.var /= double(s.size());
  return p;
}

double ac1(const AcStats& s) { return s.var * (3 - 4 * s.rho2 - 4 * s.rho4 + 4 * s.rho6 - s.rho8); }
double ac2(const AcStats& s) { return s.var * (13 - 4 * s.rho2 - 12 * s.rho4 + 4 * s.rho6 + s.rho8); }
double ac3(const AcStats& s) { return s.var * (3 - s.rho2 - 2 * s.rho4 + s.rho6); }
double ac4(const AcStats& s) { return s.var * (7 - 2 * s.rho2 - 8 * s.rho4 + 2 * s.rho6 + s.rho8); }

BiasK bias_k(const JitterStats& j) {
  auto ratio = [](double num, double den) { return den != 0.0 ? num / den : 0.0; };
  BiasK k;
  const double ne1 = ac1(j.n_eta), ne2 = ac2(j.n_eta), np1 = ac1(j.n_phi), np2 = ac2(j.n_phi);
  k.eta[0] = ratio(ne1, 4 * ac1(j.eta) + 4 * ne1 + 2 * ac1(j.theta));
  k.eta[1] = ratio(ne1, 4 * ac1(j.eta) + 4 * ne1 + 6 * ac1(j.h));
  k.eta[2] = ratio(ne2, 4 * ac2(j.eta) + 4 * ne2 + 2 * ac4(j.theta) + 12 * ac3(j.h));
  k.eta[3] = ratio(ne2, 4 * ac2(j.eta) + 4 * ne2 + 4 * ac3(j.theta) + 6 * ac4(j.h));
  k.phi[0] = ratio(np1, 4 * ac1(j.phi) + 4 * np1);
  k.phi[1] = ratio(np1, 4 * ac1(j.phi) + 4 * np1 + 8 * ac1(j.phi_sc));
  k.phi[2] = ratio(np2, 4 * ac2(j.phi) + 4 * np2 + 16 * ac3(j.phi_sc));
  k.phi[3] = ratio(np2, 4 * ac2(j.phi) + 4 * np2 + 8 * ac4(j.phi_sc));
  return k;
}

Coefficients predicted_bias(const BiasK& k, const Coefficients& c) {
  Coefficients b{};
  for (Angle a : {Angle::eta, Angle::phi}) {
    const std::array<double, 4>& kk = a == Angle::eta ? k.eta : k.phi;
    for (Mosa ij : all_mosas) {
      const Mosa ik = adjacent(ij);
      const double rj = c[coeff_index(Side::rx, a, ij)], rk = c[coeff_index(Side::rx, a, ik)];
      const double tj = c[coeff_index(Side::tx, a, ij)], tk = c[coeff_index(Side::tx, a, ik)];
      const double s1 = rj + rk - tj - tk, s2 = rj - rk - tj + tk, s3 = rj + rk + tj + tk,
                   s4 = rj - rk + tj - tk;
      b[coeff_index(Side::rx, a, ij)] = -(kk[0] * s1 + kk[1] * s2 + kk[2] * s3 + kk[3] * s4);
      b[coeff_index(Side::tx, a, ij)] = -(-kk[0] * s1 - kk[1] * s2 + kk[2] * s3 + kk[3] * s4);
    }
  }
  return b;
}

double equal_bias_rms(const BiasK& k, double level) {
  return std::sqrt(8.0 * (k.eta[2] * k.eta[2] + k.phi[2] * k.phi[2])) * std::abs(level);
}

namespace {
template <class Container>
AcStats pooled_filtered(const Container& series, const Filter& f, const Segment& s, double tau, double fs) {
  std::vector<std::span<const double>> in(series.begin(), series.end());
  std::vector<std::vector<double>> y(in.size(), std::vector<double>(s.fit_size()));
  const std::vector<std::span<double>> out(y.begin(), y.end());
  f.apply(in, s, out);
  std::vector<AcStats> st;
  for (const std::vector<double>& v : y) st.push_back(autocorrelation_stats(v, tau, fs));
  return pooled(st);
}
}  // namespace

JitterStats jitter_stats(const JitterSeries& j, const Filter& f, const Segment& s, double tau, double fs) {
  return {pooled_filtered(j.theta, f, s, tau, fs),  pooled_filtered(j.h, f, s, tau, fs),
          pooled_filtered(j.phi_sc, f, s, tau, fs), pooled_filtered(j.eta, f, s, tau, fs),
          pooled_filtered(j.phi, f, s, tau, fs),    pooled_filtered(j.n_eta, f, s, tau, fs),
          pooled_filtered(j.n_phi, f, s, tau, fs)};
}

double mean_delay(const tdi::Delays& d) {
  const std::size_t n = d.size();
  if (n == 0) throw InputError("mean_delay: no samples");
  double s = 0.0;
  for (Mosa m : all_mosas)
    for (double t : d.tau[m]) s += t;
  return s / double(n * n_mosa);
}

}  // namespace ttlsim::inference
