#include "tdi/combination.hpp"

#include <algorithm>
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
  // Walk the chains in lexicographic order keeping the shifts of the current prefix path, so a
  // shared prefix (Ḋ_121 inside Ḋ_12131 …) is interpolated once.
  std::vector<std::pair<Chain, ChainShift>> path;
  for (auto& [c, uses] : by_chain) {
    PreparedChain pc;
    pc.chain = c;
    if (c.empty()) {
      pc.valid = {0, n_};
    } else {
      while (!path.empty() && !(path.back().first.size() < c.size() &&
                                std::equal(path.back().first.begin(), path.back().first.end(), c.begin())))
        path.pop_back();
      while (path.empty() || path.back().first.size() < c.size()) {
        const std::size_t len = path.empty() ? 1 : path.back().first.size() + 1;
        Chain prefix(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(len));
        ChainShift s =
            path.empty() ? chain_shift(d, prefix, opt) : extend(d, path.back().second, c[len - 1], opt);
        path.emplace_back(std::move(prefix), std::move(s));
      }
      const ChainShift& s = path.back().second;
      pc.stencil.emplace(n_, d.fs, s.shift, opt.data_order);
      pc.doppler = s.doppler;
      pc.valid = dsp::intersect(s.valid, pc.stencil->valid());
    }
    chains_.push_back(std::move(pc));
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

namespace {

constexpr std::size_t block = 128;

// y[kk] += f·dop[kk]·Σ_j w[j][kk]·x[kk + j] for nb samples whose stencils start at x + kk.
void apply_contiguous(const double* w, std::size_t m, const double* x, const double* dop, double f,
                      std::size_t nb, double* y) {
  constexpr std::size_t lanes = 8;
  std::size_t kk0 = 0;
  for (; kk0 + lanes <= nb; kk0 += lanes) {
    double acc[lanes] = {};
    for (std::size_t j = 0; j < m; ++j) {
      const double* wj = w + j * block + kk0;
      const double* xj = x + kk0 + j;
      for (std::size_t q = 0; q < lanes; ++q) acc[q] += wj[q] * xj[q];
    }
    for (std::size_t q = 0; q < lanes; ++q) y[kk0 + q] += f * dop[kk0 + q] * acc[q];
  }
  for (; kk0 < nb; ++kk0) {
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) acc += w[j * block + kk0] * x[kk0 + j];
    y[kk0] += f * dop[kk0] * acc;
  }
}

// The same for stencils starting at x + start[kk].
void apply_general(const double* w, std::size_t m, const double* x, const std::int64_t* start,
                   const double* dop, double f, std::size_t nb, double* y) {
  for (std::size_t kk = 0; kk < nb; ++kk) {
    const double* xs = x + start[kk];
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) acc += w[j * block + kk] * xs[j];
    y[kk] += f * dop[kk] * acc;
  }
}

}  // namespace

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

  const auto m = static_cast<std::size_t>(order_) + 1;
  std::vector<double> w(m * block);
  double mu[block];
  std::int64_t start[block];
  struct Task {
    const double* x;
    double* y;
    double factor;
  };
  std::vector<Task> tasks;
  for (std::size_t ci = 0; ci < chains_.size(); ++ci) {
    const PreparedChain& c = chains_[ci];
    tasks.clear();
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (const Use& u : uses_[ci])
        if (!sets[s].series[u.input].empty())
          tasks.push_back({sets[s].series[u.input].data(), res[s].out[u.output].data(), u.factor});
    if (tasks.empty()) continue;
    if (!c.stencil) {
      for (const Task& t : tasks)
        for (std::size_t k = 0; k < n_; ++k) t.y[k] += t.factor * t.x[k];
      continue;
    }
    const dsp::FractionalShift& st = *c.stencil;
    for (std::size_t k0 = c.valid.first; k0 < c.valid.last; k0 += block) {
      const std::size_t nb = std::min(block, c.valid.last - k0);
      bool contiguous = true;
      const std::int64_t offset = st.start(k0) - static_cast<std::int64_t>(k0);
      for (std::size_t kk = 0; kk < nb; ++kk) {
        mu[kk] = st.mu(k0 + kk);
        start[kk] = st.start(k0 + kk);
        contiguous = contiguous && start[kk] == offset + static_cast<std::int64_t>(k0 + kk);
      }
      dsp::lagrange_weights_transposed(order_, std::span<const double>(mu, nb), w, block);
      const double* dop = c.doppler.data() + k0;
      for (const Task& t : tasks) {
        if (contiguous)
          apply_contiguous(w.data(), m, t.x + static_cast<std::int64_t>(k0) + offset, dop, t.factor, nb,
                           t.y + k0);
        else
          apply_general(w.data(), m, t.x, start, dop, t.factor, nb, t.y + k0);
      }
    }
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
