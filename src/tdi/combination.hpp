#pragma once
// A TDI combination as plain data (PyTDI's model):
//   out(t) = Σ_terms factor · Ḋ_chain input(t),
// built symbolically (sums, scalings, delays of combinations), then prepared once for a set of
// delays and evaluated cheaply on any number of input sets.
#include <cstddef>
#include <span>
#include <vector>

#include "tdi/delays.hpp"

namespace ttlsim::tdi {

struct Term {
  double factor = 1.0;
  Chain chain;            // Ḋ_{chain[0]} Ḋ_{chain[1]} … (empty: no delay)
  std::size_t input = 0;  // which input series (e.g. index(Mosa) for the six η)
  bool operator==(const Term&) const = default;
};

struct Combination {
  std::vector<Term> terms;
  // Merge terms with the same chain and input, drop zero factors, sort (chain, input).
  Combination& simplify();
  // 1 + the largest input index (0 when empty).
  std::size_t n_inputs() const;
};

// The single input `input`, undelayed.
Combination input(std::size_t input, double factor = 1.0);
Combination operator+(Combination a, const Combination& b);
Combination operator-(Combination a, const Combination& b);
Combination operator*(double f, Combination a);
// Ḋ_c applied to a combination: c is prepended to every chain.
Combination delayed(const Chain& c, Combination a);

// One set of input series for evaluation. series[i] is input i; an empty span is an input that is
// identically zero (its terms are skipped). All non-empty series have the delays' length; samples
// outside `valid` are not trusted (they only limit the valid range of the outputs).
struct InputSet {
  std::vector<std::span<const double>> series;
  dsp::ValidRange valid = all_samples;
};

struct Evaluated {
  std::vector<std::vector<double>> out;  // one series per output combination, 0 outside valid
  dsp::ValidRange valid;                 // samples unaffected by edges (the same for all outputs)
};

// Several output combinations prepared for one set of delays (which must outlive the object).
// Evaluation walks the tree of chain prefixes depth first (Ḋ_121 inside Ḋ_12131 …): each prefix's
// total shift and Doppler factor (16 bytes per sample) is computed once from its parent's, every
// chain that is a term computes its Lagrange weights block by block once and applies them to
// every input set of the call, and a chain's series are dropped as soon as its subtree is done
// (memory: the series of one root-to-leaf path, not of all 43 chains of X, Y, Z). The walk visits
// the chains in lexicographic order, so the terms of every output are summed in that order. Pass
// all input sets that share the delays (full readout and regressors) in one evaluate() call.
class PreparedCombination {
 public:
  PreparedCombination(std::vector<Combination> outputs, const Delays& d, const Options& opt = {});
  PreparedCombination(std::vector<Combination>, const Delays&&, const Options& = {}) = delete;

  std::size_t size() const { return n_; }
  std::size_t n_outputs() const { return outputs_.size(); }
  std::size_t n_inputs() const { return n_inputs_; }
  std::size_t n_chains() const { return chains_.size(); }
  const std::vector<Combination>& outputs() const { return outputs_; }

  std::vector<Evaluated> evaluate(std::span<const InputSet> sets) const;
  // The same with the outputs built from the series of `recycled` (e.g. a previous call's, which
  // are consumed): series of the right length are overwritten, not zero-filled and faulted in anew.
  std::vector<Evaluated> evaluate(std::span<const InputSet> sets,
                                  std::vector<std::vector<double>> recycled) const;
  Evaluated evaluate(const InputSet& set) const;

 private:
  struct Use {  // term `factor · Ḋ_chain input` of output `output`
    std::size_t output;
    std::size_t input;
    double factor;
  };
  struct Node {                  // a chain prefix (the root is the identity)
    Mosa link = Mosa::m12;       // innermost link added to the parent's chain
    std::vector<Use> uses;       // empty: a prefix that is not itself a term
    std::vector<Node> children;  // in increasing link order
  };
  struct Walk;  // evaluation state of one evaluate() call
  void visit(Walk& w, const Node& node, std::size_t depth, std::span<const double> shift,
             std::span<const double> doppler, dsp::ValidRange delay_valid) const;
  void apply(Walk& w, const Node& node, const double* shift, const double* doppler,
             dsp::ValidRange valid) const;
  dsp::ValidRange term_valid(const double* shift, dsp::ValidRange chain_valid,
                             dsp::ValidRange input_valid) const;

  const Delays* delays_;
  Options opt_;
  std::size_t n_;
  double fs_;
  int order_;
  std::vector<Combination> outputs_;
  std::size_t n_inputs_ = 0;
  std::vector<Chain> chains_;  // the term chains, sorted
  Node root_;
  std::size_t depth_ = 0;  // longest chain
};

}  // namespace ttlsim::tdi
