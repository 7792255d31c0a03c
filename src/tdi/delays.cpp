#include "tdi/delays.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ttlsim::tdi {

namespace {
// The delays' length, checking only that all twelve series have it: Delays::size() also scans
// every value for finiteness, too slow to repeat for each chain (PreparedCombination and
// RegressorInputs call it once).
std::size_t length(const Delays& d) {
  const std::size_t n = d.tau[Mosa::m12].size();
  for (Mosa m : all_mosas)
    for (const auto* series : {&d.tau[m], &d.tau_dot[m]})
      if (series->size() != n)
        throw std::invalid_argument("Delays: link " + std::string(name(m)) + " has " +
                                    std::to_string(series->size()) + " samples, link 12 has " +
                                    std::to_string(n));
  return n;
}
}  // namespace

std::size_t Delays::size() const {
  if (!(fs > 0.0) || !std::isfinite(fs)) throw std::invalid_argument("Delays: fs must be a positive number");
  const std::size_t n = length(*this);
  for (Mosa m : all_mosas)
    for (const auto* series : {&tau[m], &tau_dot[m]})
      for (double v : *series)
        if (!std::isfinite(v))
          throw std::invalid_argument("Delays: non-finite delay or delay rate on link " +
                                      std::string(name(m)));
  return n;
}

Chain chain(std::string_view indices) {
  Chain c;
  if (indices.empty()) return c;
  auto sc = [&](char ch) {
    if (ch < '1' || ch > '3')
      throw std::invalid_argument("delay chain '" + std::string(indices) + "': bad index");
    return ch - '0';
  };
  if (indices.size() < 2)
    throw std::invalid_argument("delay chain '" + std::string(indices) + "' has no link");
  for (std::size_t p = 0; p + 1 < indices.size(); ++p) {
    const int i = sc(indices[p]), j = sc(indices[p + 1]);
    if (i == j)
      throw std::invalid_argument("delay chain '" + std::string(indices) + "' repeats a spacecraft");
    c.push_back(mosa_of(i, j));
  }
  return c;
}

std::string chain_name(const Chain& c) {
  std::string s;
  for (std::size_t p = 0; p < c.size(); ++p) {
    if (p == 0)
      s += static_cast<char>('0' + sc_of(c[p]));
    else if (sc_of(c[p]) != remote_sc_of(c[p - 1]))
      throw std::invalid_argument("chain_name: links do not form a walk");
    s += static_cast<char>('0' + remote_sc_of(c[p]));
  }
  return s;
}

namespace {
// Hold the first/last valid value outside [first, last) so a shift stays continuous.
void hold_edges(std::span<double> v, dsp::ValidRange r) {
  if (r.empty()) return;
  for (std::size_t k = 0; k < r.first; ++k) v[k] = v[r.first];
  for (std::size_t k = r.last; k < v.size(); ++k) v[k] = v[r.last - 1];
}
}  // namespace

dsp::ValidRange first_link_into(const Delays& d, Mosa link, std::span<double> shift,
                                std::span<double> doppler, const Options& opt) {
  const std::size_t n = length(d);
  if (shift.size() != n || doppler.size() != n)
    throw std::invalid_argument("first_link_into: output series do not match the delays");
  // The outermost delay is read at t itself: no interpolation.
  for (std::size_t k = 0; k < n; ++k) {
    shift[k] = -d.tau[link][k];
    doppler[k] = opt.doppler ? 1.0 - d.tau_dot[link][k] : 1.0;
  }
  return {0, n};
}

dsp::ValidRange extend_into(const Delays& d, std::span<const double> shift, std::span<const double> doppler,
                            dsp::ValidRange valid, Mosa link, std::span<double> shift_out,
                            std::span<double> doppler_out, const Options& opt) {
  const std::size_t n = shift.size();
  if (d.tau[link].size() != n || d.tau_dot[link].size() != n || doppler.size() != n ||
      shift_out.size() != n || doppler_out.size() != n)
    throw std::invalid_argument("extend: series of link " + std::string(name(link)) +
                                " do not match the chain");
  const dsp::ValidRange at = dsp::shift_valid(shift, d.fs, opt.delay_order);
  // s ← s − τ(t + s); τ̇(t + s) goes to doppler_out first, then d ← d·(1 − τ̇(t + s)).
  std::copy(shift.begin(), shift.end(), shift_out.begin());
  std::fill(doppler_out.begin(), doppler_out.end(), 0.0);
  const dsp::ShiftTarget both[] = {{d.tau[link].data(), shift_out.data(), -1.0},
                                   {d.tau_dot[link].data(), doppler_out.data(), 1.0}};
  dsp::accumulate_shifted(shift, d.fs, opt.delay_order, both, {}, at);
  for (std::size_t k = 0; k < n; ++k)
    doppler_out[k] = opt.doppler ? doppler[k] * (1.0 - doppler_out[k]) : 1.0;
  const dsp::ValidRange out = dsp::intersect(valid, at);
  hold_edges(shift_out, out);
  return out;
}

ChainShift extend(const Delays& d, const ChainShift& c, Mosa link, const Options& opt) {
  const std::size_t n = c.shift.size();
  ChainShift out{std::vector<double>(n), std::vector<double>(n), {}};
  out.valid = extend_into(d, c.shift, c.doppler, c.valid, link, out.shift, out.doppler, opt);
  return out;
}

ChainShift chain_shift(const Delays& d, const Chain& c, const Options& opt) {
  const std::size_t n = length(d);
  ChainShift s{std::vector<double>(n, 0.0), std::vector<double>(n, 1.0), {0, n}};
  for (std::size_t p = 0; p < c.size(); ++p) {
    if (p == 0)
      s.valid = first_link_into(d, c[0], s.shift, s.doppler, opt);
    else
      s = extend(d, s, c[p], opt);
  }
  return s;
}

dsp::Shifted doppler_delay(const Delays& d, const Chain& c, std::span<const double> x, const Options& opt) {
  const auto cs = chain_shift(d, c, opt);
  if (x.size() != cs.shift.size())
    throw std::invalid_argument("doppler_delay: series has " + std::to_string(x.size()) +
                                " samples, delays have " + std::to_string(cs.shift.size()));
  const dsp::FractionalShift fsh(d.fs, cs.shift, opt.data_order);
  dsp::Shifted r{fsh.apply(x), dsp::intersect(cs.valid, fsh.valid())};
  for (std::size_t k = 0; k < r.y.size(); ++k) r.y[k] = r.valid.contains(k) ? r.y[k] * cs.doppler[k] : 0.0;
  return r;
}

}  // namespace ttlsim::tdi
