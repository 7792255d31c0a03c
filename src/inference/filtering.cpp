#include "inference/filtering.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dsp/sos_filter.hpp"

namespace ttlsim::inference {

namespace {
std::string seconds(double t) { return std::to_string(t) + " s"; }
}  // namespace

Segment plan_segment(const FilterSpec& spec, std::size_t n, double fs, double t_start,
                     dsp::ValidRange valid) {
  if (!(fs > 0.0)) throw InputError("filter: sampling frequency must be > 0");
  if (!(spec.margin >= 0.0) || !std::isfinite(spec.margin))
    throw InputError("filter.margin: must be finite and >= 0 s, got " + seconds(spec.margin));
  if (!(spec.transient >= 0.0) || !std::isfinite(spec.transient))
    throw InputError("filter.transient: must be finite and >= 0 s, got " + seconds(spec.transient));
  valid = dsp::intersect(valid, {static_cast<std::size_t>(std::ceil(spec.transient * fs - 1e-9)), n});
  const auto m = static_cast<std::size_t>(std::ceil(spec.margin * fs - 1e-9));
  Segment s;
  if (!spec.window) {
    if (valid.size() <= 2 * m)
      throw InputError("filter.margin: " + seconds(spec.margin) + " at both ends leaves no data of the " +
                       seconds(double(valid.size()) / fs) + " valid");
    s = {valid.first, valid.last, valid.first + m, valid.last - m};
  } else {
    const FitWindow w = *spec.window;
    const double v0 = t_start + double(valid.first) / fs, v1 = t_start + double(valid.last - 1) / fs;
    const std::string allowed = "allowed: t0 - margin >= " + seconds(v0) +
                                " and t1 + margin <= " + seconds(v1) + " (valid data), t0 < t1";
    if (!std::isfinite(w.t0) || !std::isfinite(w.t1) || !(w.t0 < w.t1))
      throw InputError("fit window [" + seconds(w.t0) + ", " + seconds(w.t1) + "]: " + allowed);
    const double k0 = std::ceil((w.t0 - t_start) * fs - 1e-9), k1 = std::floor((w.t1 - t_start) * fs + 1e-9);
    if (k0 < double(m) + double(valid.first) || k1 + 1.0 + double(m) > double(valid.last) || k1 < k0)
      throw InputError("fit window [" + seconds(w.t0) + ", " + seconds(w.t1) + "] with margin " +
                       seconds(spec.margin) + " is outside the data: " + allowed);
    const auto f0 = static_cast<std::size_t>(k0), f1 = static_cast<std::size_t>(k1) + 1;
    s = {f0 - m, f1 + m, f0, f1};
  }
  return s;
}

namespace {
void check_segment(std::size_t n, const Segment& s, std::size_t out_size) {
  if (s.filter_last > n || s.fit_first < s.filter_first || s.fit_last > s.filter_last ||
      out_size != s.fit_size())
    throw InputError("filter: segment outside the series of " + std::to_string(n) + " samples");
}
}  // namespace

void Filter::apply(std::span<const double> x, const Segment& s, std::span<double> out) const {
  check_segment(x.size(), s, out.size());
  const std::span<const double> seg = x.subspan(s.filter_first, s.filter_last - s.filter_first);
  const std::vector<double> y = zero_phase_ ? dsp::sosfiltfilt(sos_, seg) : dsp::sosfilt(sos_, seg);
  const std::size_t off = s.fit_first - s.filter_first;
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = y[off + k];
}

void Filter::apply(std::span<const std::span<const double>> x, const Segment& s,
                   std::span<const std::span<double>> out) const {
  if (x.size() != out.size()) throw InputError("filter: as many outputs as series needed");
  if (!zero_phase_) {
    for (std::size_t i = 0; i < x.size(); ++i) apply(x[i], s, out[i]);
    return;
  }
  std::vector<std::span<const double>> seg(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    check_segment(x[i].size(), s, out[i].size());
    seg[i] = x[i].subspan(s.filter_first, s.filter_last - s.filter_first);
  }
  dsp::sosfiltfilt(sos_, seg, s.fit_first - s.filter_first, out);
}

std::vector<double> Filter::apply(std::span<const double> x, const Segment& s) const {
  std::vector<double> out(s.fit_size());
  apply(x, s, out);
  return out;
}

Filter band_pass(const FilterSpec& spec, double fs) {
  return Filter(dsp::butterworth(spec.order, dsp::BandType::bandpass, {spec.f_low, spec.f_high}, fs),
                spec.zero_phase);
}

Filter low_pass(int order, double f_cut, double fs, bool zero_phase) {
  return Filter(dsp::butterworth(order, dsp::BandType::lowpass, {f_cut}, fs), zero_phase);
}

dsp::ValidRange common_valid(std::span<const tdi::Michelson> m) {
  dsp::ValidRange v = tdi::all_samples;
  for (const tdi::Michelson& x : m) v = dsp::intersect(v, {x.first_valid, x.last_valid});
  return v;
}

namespace {
// Columns cols[j] filtered into out[j] (3N each: first channel first), all xyz series in one call.
void stack_into(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s, Basis b,
                std::span<double* const> out) {
  const std::size_t n = s.fit_size();
  std::vector<std::span<const double>> x;
  std::vector<std::span<double>> y;
  std::vector<tdi::Orthogonal> o;
  if (b == Basis::aet) o.reserve(cols.size());
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (b == Basis::xyz) {
      x.insert(x.end(), {cols[j].x, cols[j].y, cols[j].z});
    } else {
      o.push_back(tdi::aet(cols[j]));
      x.insert(x.end(), {o.back().a, o.back().e, o.back().t});
    }
    for (std::size_t c = 0; c < 3; ++c) y.emplace_back(out[j] + c * n, n);
  }
  // A single-link regressor reaches only two of X, Y, Z: its third channel is identically zero
  // and filters to zero, so it is written, not filtered.
  std::vector<std::span<const double>> xf;
  std::vector<std::span<double>> yf;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::all_of(x[i].begin(), x[i].end(), [](double v) { return v == 0.0; })) {
      std::fill(y[i].begin(), y[i].end(), 0.0);
    } else {
      xf.push_back(x[i]);
      yf.push_back(y[i]);
    }
  }
  f.apply(xf, s, yf);
}
}  // namespace

Eigen::VectorXd stack(const tdi::Michelson& m, const Filter& f, const Segment& s, Basis b) {
  Eigen::VectorXd v(Eigen::Index(3 * s.fit_size()));
  double* const out[] = {v.data()};
  stack_into({&m, 1}, f, s, b, out);
  return v;
}

Eigen::MatrixXd stack_columns(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s,
                              Basis b) {
  Eigen::MatrixXd a(Eigen::Index(3 * s.fit_size()), Eigen::Index(cols.size()));
  stack_columns_into(cols, f, s, b, a, 0);
  return a;
}

void stack_columns_into(std::span<const tdi::Michelson> cols, const Filter& f, const Segment& s, Basis b,
                        Eigen::MatrixXd& a, Eigen::Index first_col) {
  if (a.rows() != Eigen::Index(3 * s.fit_size()) || first_col < 0 ||
      first_col + Eigen::Index(cols.size()) > a.cols())
    throw InputError("stack: matrix of " + std::to_string(a.rows()) + " x " + std::to_string(a.cols()) +
                     " cannot take " + std::to_string(cols.size()) + " columns of " +
                     std::to_string(3 * s.fit_size()) + " rows from column " + std::to_string(first_col));
  std::vector<double*> out(cols.size());
  for (std::size_t j = 0; j < cols.size(); ++j) out[j] = a.col(first_col + Eigen::Index(j)).data();
  stack_into(cols, f, s, b, out);
}

}  // namespace ttlsim::inference
