#include "instrument/beatnote_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dsp/fir_design.hpp"
#include "dsp/lagrange.hpp"
#include "dsp/vector_lanes.hpp"

namespace ttlsim::instrument {

namespace {
constexpr std::size_t block_size = 8192;
constexpr double max_light_time = 20.0;  // [s] bound on τ_ij used to size the delay line
enum Kind : std::size_t { isi = 0, rfi = 1, tmi = 2, tau = 3, tau_dot = 4, n_kinds = 5 };
std::size_t channel(Kind k, Mosa m) { return static_cast<std::size_t>(k) * n_mosa + index(m); }

double at(std::span<const double> s, std::size_t k) { return s.empty() ? 0.0 : s[k]; }

using dsp::load4;
using dsp::v4;

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // v4 values inside the kernel: no ABI crosses here
// D_ij by Lagrange interpolation: y[k] = Σ_j w[j·n + k]·x[start[k] + j], summed over j = 0 … m − 1
// in order from 0. Runs of 16 samples whose stencils advance by one sample each (all but the
// samples where ⌊t − τ⌋ skips or repeats, since |τ̇| ≪ 1) read the line as one contiguous
// window, four samples per vector.
TTLSIM_LANE_KERNEL void interpolate(const double* w, std::size_t m, const double* x,
                                    const std::int64_t* start, std::size_t n, double* y) {
  constexpr std::size_t lanes = 16;
  auto scalar = [&](std::size_t k) {
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) acc += w[j * n + k] * x[start[k] + static_cast<std::int64_t>(j)];
    y[k] = acc;
  };
  auto contiguous = [&](std::size_t k0) {
    for (std::size_t q = 1; q < lanes; ++q)
      if (start[k0 + q] != start[k0] + static_cast<std::int64_t>(q)) return false;
    return true;
  };
  std::size_t k0 = 0;
  for (; k0 + lanes <= n; k0 += lanes) {
    if (!contiguous(k0)) {
      for (std::size_t k = k0; k < k0 + lanes; ++k) scalar(k);
      continue;
    }
    v4 a0 = {}, a1 = {}, a2 = {}, a3 = {};
    const double* xs = x + start[k0];
    for (std::size_t j = 0; j < m; ++j) {
      const double* wj = w + j * n + k0;
      const double* xj = xs + j;
      a0 += load4(wj) * load4(xj);
      a1 += load4(wj + 4) * load4(xj + 4);
      a2 += load4(wj + 8) * load4(xj + 8);
      a3 += load4(wj + 12) * load4(xj + 12);
    }
    std::memcpy(y + k0, &a0, sizeof a0);
    std::memcpy(y + k0 + 4, &a1, sizeof a1);
    std::memcpy(y + k0 + 8, &a2, sizeof a2);
    std::memcpy(y + k0 + 12, &a3, sizeof a3);
  }
  for (; k0 < n; ++k0) scalar(k0);
}
#pragma GCC diagnostic pop
}  // namespace

std::vector<double> default_adc_taps(double fs) { return dsp::kaiser_lowpass(240.0, 1.1, 2.9, fs); }

BeatnoteSimulator::BeatnoteSimulator(const orbits::Orbits& orbits, TimeGrid grid, NoiseKey key,
                                     InstrumentConfig cfg)
    : orbits_(orbits), grid_(grid), cfg_(std::move(cfg)), noises_(key, cfg_.levels, cfg_.noises, grid.fs()) {
  dsp::check_lagrange_order(cfg_.interpolation_order);
  if (cfg_.decimation < 1)
    throw InputError("instrument: decimation = " + std::to_string(cfg_.decimation) + ", allowed ≥ 1");
  if (grid_.size == 0) throw InputError("instrument: empty physics time grid");
  orbits_.require_range(grid_.t0, grid_.t_end());
  if (cfg_.adc_taps.empty()) cfg_.adc_taps = default_adc_taps(grid_.fs());

  const double fs = grid_.fs();
  const auto half = static_cast<std::size_t>(cfg_.interpolation_order + 1) / 2;
  history_ = static_cast<std::size_t>(std::ceil(max_light_time * fs)) + 2 * half + 2;
  preroll_ = history_;
  line_start_ = -static_cast<std::int64_t>(preroll_);

  adc_.reserve(n_kinds * n_mosa);
  for (std::size_t c = 0; c < n_kinds * n_mosa; ++c) adc_.emplace_back(cfg_.adc_taps, cfg_.decimation);
  out_.adc_delay = adc_.front().delay_seconds(fs);
  out_.grid = TimeGrid{grid_.t0, grid_.dt * cfg_.decimation, 0};
  out_.delays.fs = fs / cfg_.decimation;
  const std::size_t n_out = (grid_.size + static_cast<std::size_t>(cfg_.decimation) - 1) /
                            static_cast<std::size_t>(cfg_.decimation);
  for (auto* s : {&out_.beatnotes.isi, &out_.beatnotes.rfi, &out_.beatnotes.tmi, &out_.delays.tau,
                  &out_.delays.tau_dot})
    for (auto& v : *s) v.reserve(n_out);

  // Lasers before t0: the beams received during the first τ were emitted then (no slots yet).
  std::vector<std::vector<double>> pre(n_mosa, std::vector<double>(preroll_));
  std::vector<std::vector<double>> scratch(5 * n_mosa, std::vector<double>(preroll_));
  NoiseBlock nb;
  for (Mosa m : all_mosas) {
    const std::size_t i = index(m);
    nb.laser[m] = pre[i];
    nb.oms_isi[m] = scratch[i];
    nb.oms_rfi[m] = scratch[n_mosa + i];
    nb.oms_tmi[m] = scratch[2 * n_mosa + i];
    nb.backlink[m] = scratch[3 * n_mosa + i];
    nb.tm_velocity[m] = scratch[4 * n_mosa + i];
  }
  // Only the laser of the pre-roll is used; the other noises of that interval are discarded so
  // that every noise stream stays aligned with physics sample index (draw k ↔ sample k − preroll).
  noises_.generate(nb);
  for (Mosa m : all_mosas) line_[m] = pre[index(m)];
}

void BeatnoteSimulator::push(std::size_t n, const SlotBlock& slots) {
  if (position_ + n > grid_.size)
    throw std::invalid_argument("BeatnoteSimulator: pushing past the end of the physics grid");
  auto check = [n](const PerMosa<std::span<const double>>& s, const char* what) {
    for (Mosa m : all_mosas)
      if (!s[m].empty() && s[m].size() != n)
        throw std::invalid_argument(std::string("BeatnoteSimulator: slot ") + what + "/" +
                                    std::string(name(m)) + " has the wrong length");
  };
  check(slots.bench_velocity, "bench_velocity");
  check(slots.tm_velocity, "tm_velocity");
  check(slots.ttl_rx, "ttl_rx");
  check(slots.ttl_tx, "ttl_tx");
  emit_block(n, slots);
}

void BeatnoteSimulator::emit_block(std::size_t n, const SlotBlock& slots) {
  constexpr double nu0_c = constants::nu0 / constants::c;
  const double fs = grid_.fs();
  const int order = cfg_.interpolation_order;
  const auto h = static_cast<std::int64_t>((order - 1) / 2);
  const auto k0 = static_cast<std::int64_t>(position_);

  // Noises of this block (generate() writes every sample of every span).
  std::vector<std::vector<double>>& buf = noise_;
  buf.resize(6 * n_mosa);
  for (auto& b : buf) b.resize(n);
  NoiseBlock nb;
  for (Mosa m : all_mosas) {
    const std::size_t i = index(m);
    nb.laser[m] = buf[i];
    nb.oms_isi[m] = buf[n_mosa + i];
    nb.oms_rfi[m] = buf[2 * n_mosa + i];
    nb.oms_tmi[m] = buf[3 * n_mosa + i];
    nb.backlink[m] = buf[4 * n_mosa + i];
    nb.tm_velocity[m] = buf[5 * n_mosa + i];
  }
  noises_.generate(nb);

  // Emitted beams enter the delay lines first: a beam is received no earlier than 1 s later.
  for (Mosa m : all_mosas) {
    auto& line = line_[m];
    for (std::size_t k = 0; k < n; ++k)
      line.push_back(nb.laser[m][k] - nu0_c * (at(slots.ttl_tx[m], k) - at(slots.bench_velocity[m], k)));
  }

  const orbits::LinkSeries ltt = orbits_.link_series(TimeGrid{grid_.time(position_), grid_.dt, n});
  const std::size_t m_w = static_cast<std::size_t>(order) + 1;
  for (auto* v : {&mu_, &delayed_, &isi_, &rfi_, &tmi_}) v->resize(n);
  w_.resize(m_w * n);  // every weight is written by lagrange_weights_transposed
  start_.resize(n);
  std::vector<double>&mu = mu_, &w = w_, &delayed = delayed_, &isi_b = isi_, &rfi_b = rfi_, &tmi_b = tmi_;
  std::vector<std::int64_t>& start = start_;
  for (Mosa ij : all_mosas) {
    const Mosa ji = distant(ij), ik = adjacent(ij);
    const auto& line = line_[ji];
    // D_ij: the emitted beam of ji at t_k − τ_ij(t_k), centred Lagrange interpolation.
    for (std::size_t k = 0; k < n; ++k) {
      const double tau = ltt.ltt[ij][k];
      const double pos = static_cast<double>(k0 + static_cast<std::int64_t>(k)) - tau * fs;
      const double fl = std::floor(pos);
      start[k] = static_cast<std::int64_t>(fl) - h - line_start_;
      mu[k] = pos - fl;
      if (start[k] < 0 || start[k] + order >= static_cast<std::int64_t>(line.size()))
        throw NumericalError("instrument: light travel time " + std::to_string(tau) + " s of link " +
                             std::string(name(ij)) + " outside the supported range (≥ 1 s, ≤ 20 s)");
    }
    dsp::lagrange_weights_transposed(order, mu, w, n);
    interpolate(w.data(), m_w, line.data(), start.data(), n, delayed.data());
    for (std::size_t k = 0; k < n; ++k) {
      const double doppler = cfg_.doppler ? 1.0 - ltt.ltt_rate[ij][k] : 1.0;
      const double distant_beam =
          doppler * delayed[k] - nu0_c * (at(slots.ttl_rx[ij], k) - at(slots.bench_velocity[ij], k));
      const double p_local = nb.laser[ij][k], p_adjacent = nb.laser[ik][k];
      const double bench = p_adjacent + nb.backlink[ij][k] - p_local;
      const double v_tm = at(slots.tm_velocity[ij], k) + nb.tm_velocity[ij][k];
      isi_b[k] = distant_beam - p_local + nb.oms_isi[ij][k];
      rfi_b[k] = bench + nb.oms_rfi[ij][k];
      tmi_b[k] = bench + 2.0 * nu0_c * (at(slots.bench_velocity[ij], k) - v_tm) + nb.oms_tmi[ij][k];
    }
    adc_[channel(isi, ij)].push(isi_b, out_.beatnotes.isi[ij]);
    adc_[channel(rfi, ij)].push(rfi_b, out_.beatnotes.rfi[ij]);
    adc_[channel(tmi, ij)].push(tmi_b, out_.beatnotes.tmi[ij]);
    adc_[channel(tau, ij)].push(ltt.ltt[ij], out_.delays.tau[ij]);
    adc_[channel(tau_dot, ij)].push(ltt.ltt_rate[ij], out_.delays.tau_dot[ij]);
  }

  // Keep only the history the next blocks can reach (all lines have one length and start).
  const std::size_t size = line_[Mosa::m12].size();
  if (size > 4 * history_) {
    const auto drop = static_cast<std::ptrdiff_t>(size - history_);
    for (Mosa m : all_mosas) line_[m].erase(line_[m].begin(), line_[m].begin() + drop);
    line_start_ += drop;
  }
  position_ += n;
}

InstrumentOutput BeatnoteSimulator::finish() {
  if (position_ != grid_.size)
    throw std::logic_error("BeatnoteSimulator::finish: " + std::to_string(position_) + " of " +
                           std::to_string(grid_.size) + " samples pushed");
  // Drop the ADC start-up (outputs whose filter window reaches before t0), so every output sample
  // is a full-filter output: the output grid starts `warmup` samples after t0.
  const auto warmup = (cfg_.adc_taps.size() - 1 + static_cast<std::size_t>(cfg_.decimation) - 1) /
                      static_cast<std::size_t>(cfg_.decimation);
  auto crop = [warmup](PerMosa<std::vector<double>>& s) {
    for (auto& v : s) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(warmup, v.size())));
  };
  crop(out_.beatnotes.isi);
  crop(out_.beatnotes.rfi);
  crop(out_.beatnotes.tmi);
  crop(out_.delays.tau);
  crop(out_.delays.tau_dot);
  out_.grid.t0 = grid_.t0 + static_cast<double>(warmup) * out_.grid.dt;
  out_.grid.size = out_.beatnotes.isi[Mosa::m12].size();
  return std::move(out_);
}

InstrumentOutput simulate_instrument(const orbits::Orbits& orbits, TimeGrid grid, NoiseKey key,
                                     const InstrumentConfig& cfg) {
  BeatnoteSimulator sim(orbits, grid, key, cfg);
  while (sim.position() < grid.size) sim.push(std::min(block_size, grid.size - sim.position()));
  return sim.finish();
}

}  // namespace ttlsim::instrument
