#include "tdi/combination.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "core/page_advice.hpp"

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
    : delays_(&d), opt_(opt), n_(d.size()), fs_(d.fs), order_(opt.data_order), outputs_(std::move(outputs)) {
  dsp::check_lagrange_order(opt.data_order);
  dsp::check_lagrange_order(opt.delay_order);
  std::map<Chain, std::vector<Use>> by_chain;  // sorted: a prefix comes before its extensions
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    outputs_[o].simplify();
    n_inputs_ = std::max(n_inputs_, outputs_[o].n_inputs());
    for (const Term& t : outputs_[o].terms) by_chain[t.chain].push_back({o, t.input, t.factor});
  }
  // The prefix tree; inserting in sorted order appends every node's children in increasing order.
  for (auto& [c, uses] : by_chain) {
    Node* node = &root_;
    for (Mosa l : c) {
      if (node->children.empty() || node->children.back().link != l)
        node->children.push_back(Node{l, {}, {}});
      node = &node->children.back();
    }
    node->uses = std::move(uses);
    chains_.push_back(c);
    depth_ = std::max(depth_, c.size());
  }
}

struct PreparedCombination::Walk {
  std::span<const InputSet> sets;
  std::vector<Evaluated>& res;
  std::vector<std::vector<double>> series;  // shift and Doppler factor of each depth's chain
  std::vector<dsp::ShiftTarget> tasks;
  std::vector<std::vector<char>> written;  // [set][output]: a term has been assigned
};

dsp::ValidRange PreparedCombination::term_valid(const double* shift, dsp::ValidRange chain_valid,
                                                dsp::ValidRange input_valid) const {
  const dsp::ValidRange in = dsp::intersect(input_valid, {0, n_});
  if (!shift) return in;
  std::size_t first = chain_valid.first, last = chain_valid.last;
  const auto a = static_cast<std::int64_t>(in.first), b = static_cast<std::int64_t>(in.last);
  auto start = [&](std::size_t k) { return dsp::stencil_start(k, shift[k], fs_, order_); };
  while (first < last && start(first) < a) ++first;
  while (last > first && start(last - 1) + order_ > b - 1) --last;
  return {first, last};
}

// One term chain (shift null: the identity) on every input set: the sets' valid ranges shrink to
// its stencils, and its terms are accumulated into the outputs. An output's first term is
// assigned (0 + term: the bits of adding into zeros) and zeroes the samples outside its range, so
// the outputs are never zero-filled first.
void PreparedCombination::apply(Walk& w, const Node& node, const double* shift, const double* doppler,
                                dsp::ValidRange valid) const {
  for (std::size_t s = 0; s < w.sets.size(); ++s)
    w.res[s].valid = dsp::intersect(w.res[s].valid, term_valid(shift, valid, w.sets[s].valid));
  w.tasks.clear();
  for (std::size_t s = 0; s < w.sets.size(); ++s)
    for (const Use& u : node.uses)
      if (!w.sets[s].series[u.input].empty()) {
        char& written = w.written[s][u.output];
        w.tasks.push_back(
            {w.sets[s].series[u.input].data(), w.res[s].out[u.output].data(), u.factor, !written});
        written = 1;
      }
  if (w.tasks.empty()) return;
  if (!shift) {
    for (const auto& t : w.tasks)
      for (std::size_t k = 0; k < n_; ++k) t.y[k] = (t.assign ? 0.0 : t.y[k]) + t.factor * t.x[k];
    return;
  }
  const dsp::ValidRange inside = dsp::intersect(valid, {0, n_});
  for (const auto& t : w.tasks)
    if (t.assign) {
      std::fill(t.y, t.y + inside.first, 0.0);
      std::fill(t.y + std::max(inside.first, inside.last), t.y + n_, 0.0);
    }
  dsp::accumulate_shifted(std::span<const double>(shift, n_), fs_, order_, w.tasks,
                          std::span<const double>(doppler, n_), valid);
}

// The children of a chain (shift, doppler, delay_valid: the chain's series, empty for the root),
// each computed into the series of its depth, applied if it is a term, then walked in turn.
void PreparedCombination::visit(Walk& w, const Node& node, std::size_t depth, std::span<const double> shift,
                                std::span<const double> doppler, dsp::ValidRange delay_valid) const {
  for (const Node& child : node.children) {
    std::vector<double>& s_out = w.series[2 * depth];
    std::vector<double>& d_out = w.series[2 * depth + 1];
    s_out.resize(n_);
    d_out.resize(n_);
    const dsp::ValidRange v =
        depth == 0 ? first_link_into(*delays_, child.link, s_out, d_out, opt_)
                   : extend_into(*delays_, shift, doppler, delay_valid, child.link, s_out, d_out, opt_);
    if (!child.uses.empty())
      apply(w, child, s_out.data(), d_out.data(), dsp::intersect(v, dsp::shift_valid(s_out, fs_, order_)));
    visit(w, child, depth + 1, s_out, d_out, v);
  }
}

std::vector<Evaluated> PreparedCombination::evaluate(std::span<const InputSet> sets) const {
  return evaluate(sets, {});
}

std::vector<Evaluated> PreparedCombination::evaluate(std::span<const InputSet> sets,
                                                     std::vector<std::vector<double>> recycled) const {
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
    for (auto& y : res[s].out) {
      if (!recycled.empty()) {
        y = std::move(recycled.back());
        recycled.pop_back();
      }
      if (y.size() != n_) {
        y.clear();
        y.reserve(n_);
        core::advise_huge_pages(y.data(), n_ * sizeof(double));
        y.resize(n_);
      }
    }
    res[s].valid = dsp::intersect(set.valid, {0, n_});
  }
  recycled.clear();
  Walk w{sets,
         res,
         std::vector<std::vector<double>>(2 * depth_),
         {},
         std::vector<std::vector<char>>(sets.size(), std::vector<char>(outputs_.size(), 0))};
  if (!root_.uses.empty()) apply(w, root_, nullptr, nullptr, {0, n_});
  visit(w, root_, 0, {}, {}, {0, n_});
  w.series.clear();
  for (std::size_t s = 0; s < res.size(); ++s)
    for (std::size_t o = 0; o < outputs_.size(); ++o) {
      std::vector<double>& y = res[s].out[o];
      const dsp::ValidRange v = res[s].valid;
      if (!w.written[s][o]) {  // no term reached this output: identically zero
        std::fill(y.begin(), y.end(), 0.0);
        continue;
      }
      std::fill(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(std::min(v.first, n_)), 0.0);
      std::fill(y.begin() + static_cast<std::ptrdiff_t>(std::max(v.first, v.last)), y.end(), 0.0);
    }
  return res;
}

Evaluated PreparedCombination::evaluate(const InputSet& set) const {
  return std::move(evaluate(std::span<const InputSet>(&set, 1)).front());
}

}  // namespace ttlsim::tdi
