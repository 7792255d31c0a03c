#include "tdi/combination.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <map>
#include <new>
#include <stdexcept>
#include <string>
#include <tuple>

namespace ttlsim::tdi {

Combination& Combination::simplify() {
  std::map<std::pair<Chain, std::size_t>, double> sum;
  for (const Term& t : terms) sum[{t.chain, t.input}] += t.factor;
  terms.clear();
  for (const auto& [key, f] : sum)
    if (f != 0.0) terms.push_back({f, key.first, key.second});
  return *this;
}

std::size_t Combination::n_inputs() const {
  std::size_t n = 0;
  for (const Term& t : terms) n = std::max(n, t.input + 1);
  return n;
}

Combination input(std::size_t input, double factor) { return {{{factor, {}, input}}}; }

Combination operator+(Combination a, const Combination& b) {
  a.terms.insert(a.terms.end(), b.terms.begin(), b.terms.end());
  return a.simplify();
}

Combination operator-(Combination a, const Combination& b) { return std::move(a) + (-1.0) * b; }

Combination operator*(double f, Combination a) {
  for (Term& t : a.terms) t.factor *= f;
  return a.simplify();
}

Combination delayed(const Chain& c, Combination a) {
  for (Term& t : a.terms) t.chain.insert(t.chain.begin(), c.begin(), c.end());
  return a.simplify();
}

namespace {
// n doubles, 2 MiB aligned, advised to use transparent huge pages where the kernel has them.
double* allocate_storage(std::size_t n) {
  constexpr std::size_t huge = std::size_t{2} << 20;
  const std::size_t bytes = std::max<std::size_t>(huge, (n * sizeof(double) + huge - 1) / huge * huge);
  void* p = std::aligned_alloc(huge, bytes);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without huge pages nothing changes but speed
#endif
  return static_cast<double*>(p);
}
}  // namespace

void PreparedCombination::FreeStorage::operator()(double* p) const { std::free(p); }

PreparedCombination::PreparedCombination(std::vector<Combination> outputs, const Delays& d,
                                         const Options& opt)
    : n_(d.size()), fs_(d.fs), order_(opt.data_order), outputs_(std::move(outputs)) {
  dsp::check_lagrange_order(opt.data_order);
  dsp::check_lagrange_order(opt.delay_order);
  std::map<Chain, std::vector<Use>> by_chain;  // sorted: a prefix comes before its extensions
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    outputs_[o].simplify();
    n_inputs_ = std::max(n_inputs_, outputs_[o].n_inputs());
    for (const Term& t : outputs_[o].terms) by_chain[t.chain].push_back({o, t.input, t.factor});
  }
  // Slots for the shift and Doppler series of every non-identity chain.
  std::map<Chain, std::size_t> slot;
  for (const auto& [c, u] : by_chain)
    if (!c.empty()) slot.emplace(c, slot.size());
  storage_.reset(allocate_storage(2 * slot.size() * n_));
  auto series = [&](std::size_t s, std::size_t which) {
    return std::span<double>(storage_.get() + (2 * s + which) * n_, n_);
  };

  // Depth-first over the tree of chain prefixes: each prefix (Ḋ_121 inside Ḋ_12131 …) is
  // interpolated once; prefixes that are not themselves terms live in temporary series.
  auto children = [&](const Chain& prefix) {
    std::vector<Mosa> next;
    for (const auto& [c, u] : by_chain)
      if (c.size() > prefix.size() && std::equal(prefix.begin(), prefix.end(), c.begin()) &&
          std::find(next.begin(), next.end(), c[prefix.size()]) == next.end())
        next.push_back(c[prefix.size()]);
    return next;
  };
  std::map<Chain, dsp::ValidRange> delay_valid;
  std::function<void(const Chain&, std::span<const double>, std::span<const double>, dsp::ValidRange)> visit =
      [&](const Chain& parent, std::span<const double> shift, std::span<const double> doppler,
          dsp::ValidRange valid) {
        for (Mosa l : children(parent)) {
          Chain c = parent;
          c.push_back(l);
          std::vector<double> tmp_shift, tmp_doppler;
          std::span<double> s_out, d_out;
          if (slot.contains(c)) {
            s_out = series(slot.at(c), 0);
            d_out = series(slot.at(c), 1);
          } else {
            tmp_shift.resize(n_);
            tmp_doppler.resize(n_);
            s_out = tmp_shift;
            d_out = tmp_doppler;
          }
          const dsp::ValidRange v = parent.empty()
                                        ? first_link_into(d, l, s_out, d_out, opt)
                                        : extend_into(d, shift, doppler, valid, l, s_out, d_out, opt);
          delay_valid[c] = v;
          visit(c, s_out, d_out, v);
        }
      };
  visit({}, {}, {}, {0, n_});
  for (auto& [c, uses] : by_chain) {
    PreparedChain pc;
    pc.chain = c;
    if (c.empty()) {
      pc.valid = {0, n_};
    } else {
      const std::size_t s = slot.at(c);
      pc.shift = series(s, 0).data();
      pc.doppler = series(s, 1).data();
      pc.valid = dsp::intersect(delay_valid.at(c), dsp::shift_valid(series(s, 0), fs_, order_));
    }
    chains_.push_back(std::move(pc));
    uses_.push_back(std::move(uses));
  }
}

dsp::ValidRange PreparedCombination::term_valid(const PreparedChain& c, dsp::ValidRange input_valid) const {
  const dsp::ValidRange in = dsp::intersect(input_valid, {0, n_});
  if (c.chain.empty()) return in;
  std::size_t first = c.valid.first, last = c.valid.last;
  const auto a = static_cast<std::int64_t>(in.first), b = static_cast<std::int64_t>(in.last);
  auto start = [&](std::size_t k) { return dsp::stencil_start(k, c.shift[k], fs_, order_); };
  while (first < last && start(first) < a) ++first;
  while (last > first && start(last - 1) + order_ > b - 1) --last;
  return {first, last};
}

std::vector<Evaluated> PreparedCombination::evaluate(std::span<const InputSet> sets) const {
  std::vector<Evaluated> res(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const InputSet& set = sets[s];
    if (set.series.size() < n_inputs_)
      throw std::invalid_argument("TDI evaluate: input set " + std::to_string(s) + " has " +
                                  std::to_string(set.series.size()) + " series, the combination reads " +
                                  std::to_string(n_inputs_));
    for (std::size_t i = 0; i < set.series.size(); ++i)
      if (!set.series[i].empty() && set.series[i].size() != n_)
        throw std::invalid_argument("TDI evaluate: input " + std::to_string(i) + " of set " +
                                    std::to_string(s) + " has " + std::to_string(set.series[i].size()) +
                                    " samples, delays have " + std::to_string(n_));
    res[s].out.resize(outputs_.size());
    for (auto& y : res[s].out) y.assign(n_, 0.0);
    res[s].valid = dsp::intersect(set.valid, {0, n_});
    for (const PreparedChain& c : chains_)
      res[s].valid = dsp::intersect(res[s].valid, term_valid(c, set.valid));
  }

  std::vector<dsp::ShiftTarget> tasks;
  for (std::size_t ci = 0; ci < chains_.size(); ++ci) {
    const PreparedChain& c = chains_[ci];
    tasks.clear();
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (const Use& u : uses_[ci])
        if (!sets[s].series[u.input].empty())
          tasks.push_back({sets[s].series[u.input].data(), res[s].out[u.output].data(), u.factor});
    if (tasks.empty()) continue;
    if (c.chain.empty()) {
      for (const auto& t : tasks)
        for (std::size_t k = 0; k < n_; ++k) t.y[k] += t.factor * t.x[k];
      continue;
    }
    dsp::accumulate_shifted(std::span<const double>(c.shift, n_), fs_, order_, tasks,
                            std::span<const double>(c.doppler, n_), c.valid);
  }
  for (auto& r : res)
    for (auto& y : r.out) {
      std::fill(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(std::min(r.valid.first, n_)), 0.0);
      std::fill(y.begin() + static_cast<std::ptrdiff_t>(std::max(r.valid.first, r.valid.last)), y.end(), 0.0);
    }
  return res;
}

Evaluated PreparedCombination::evaluate(const InputSet& set) const {
  return std::move(evaluate(std::span<const InputSet>(&set, 1)).front());
}

}  // namespace ttlsim::tdi
