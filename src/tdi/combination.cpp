#include "tdi/combination.hpp"

#include <algorithm>
#include <functional>
#include <map>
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

PreparedCombination::PreparedCombination(std::vector<Combination> outputs, const Delays& d,
                                         const Options& opt)
    : n_(d.size()), order_(opt.data_order), outputs_(std::move(outputs)) {
  dsp::check_lagrange_order(opt.data_order);
  dsp::check_lagrange_order(opt.delay_order);
  std::map<Chain, std::vector<Use>> by_chain;  // sorted: a prefix comes before its extensions
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    outputs_[o].simplify();
    n_inputs_ = std::max(n_inputs_, outputs_[o].n_inputs());
    for (const Term& t : outputs_[o].terms) by_chain[t.chain].push_back({o, t.input, t.factor});
  }
  // Depth-first over the tree of chain prefixes: a shared prefix (Ḋ_121 inside Ḋ_12131 …) is
  // interpolated once, and a node's shift moves into its prepared chain after its children used it.
  std::map<Chain, PreparedChain> prepared;
  auto children = [&](const Chain& prefix) {
    std::vector<Mosa> next;
    for (const auto& [c, u] : by_chain)
      if (c.size() > prefix.size() && std::equal(prefix.begin(), prefix.end(), c.begin()) &&
          std::find(next.begin(), next.end(), c[prefix.size()]) == next.end())
        next.push_back(c[prefix.size()]);
    return next;
  };
  std::function<void(const Chain&, ChainShift)> visit = [&](const Chain& prefix, ChainShift s) {
    for (Mosa l : children(prefix)) {
      Chain child = prefix;
      child.push_back(l);
      visit(child, extend(d, s, l, opt));
    }
    if (!by_chain.contains(prefix)) return;
    PreparedChain pc;
    pc.chain = prefix;
    pc.stencil.emplace(d.fs, std::move(s.shift), opt.data_order);
    pc.doppler = std::move(s.doppler);
    pc.valid = dsp::intersect(s.valid, pc.stencil->valid());
    prepared.emplace(prefix, std::move(pc));
  };
  for (Mosa root : children({})) visit({root}, chain_shift(d, {root}, opt));
  for (auto& [c, uses] : by_chain) {
    if (c.empty()) {
      PreparedChain id;
      id.valid = {0, n_};
      chains_.push_back(std::move(id));
    } else {
      chains_.push_back(std::move(prepared.at(c)));
    }
    uses_.push_back(std::move(uses));
  }
}

dsp::ValidRange PreparedCombination::term_valid(const PreparedChain& c, dsp::ValidRange input_valid) const {
  const dsp::ValidRange in = dsp::intersect(input_valid, {0, n_});
  if (!c.stencil) return in;
  std::size_t first = c.valid.first, last = c.valid.last;
  const auto a = static_cast<std::int64_t>(in.first), b = static_cast<std::int64_t>(in.last);
  while (first < last && c.stencil->start(first) < a) ++first;
  while (last > first && c.stencil->start(last - 1) + order_ > b - 1) --last;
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
    res[s].out.assign(outputs_.size(), std::vector<double>(n_, 0.0));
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
    if (!c.stencil) {
      for (const auto& t : tasks)
        for (std::size_t k = 0; k < n_; ++k) t.y[k] += t.factor * t.x[k];
      continue;
    }
    c.stencil->accumulate(tasks, c.doppler, c.valid);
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
