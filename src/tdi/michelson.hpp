#pragma once
// Second-generation Michelson X, Y, Z (paper Eq. def-tdi-operator) and the orthogonal A, E, T.
//   X = (1 − Ḋ121 − Ḋ12131 + Ḋ1312121)(η13 + Ḋ13 η31) − (1 − Ḋ131 − Ḋ13121 + Ḋ1213131)(η12 + Ḋ12 η21)
// built from the equivalent factorised form: a1 = η12 + Ḋ12 η21, a2 = η13 + Ḋ13 η31,
// r1 = a1 + Ḋ121 a2, r2 = Ḋ131 a1 + a2, X = (Ḋ13121 − 1) r1 − (Ḋ12131 − 1) r2, which expands to
// exactly the 16 terms above; Y, Z by the cyclic permutation 1→2→3→1. (Eq. def-tdix-ttl prints
// −Ḋ1312121 and −Ḋ1213131: an erratum, docs/physics-model.md "Paper errata".)
#include <span>
#include <vector>

#include "core/indexing.hpp"
#include "tdi/combination.hpp"
#include "tdi/delays.hpp"
#include "tdi/intermediary.hpp"

namespace ttlsim::tdi {

// X as a combination of the six η inputs (input index = index(Mosa)).
Combination michelson_x();
// Cyclic permutation 1→2→3→1 applied `times` times to every link of chains and inputs
// (inputs must be link indices): X → Y → Z.
Combination permuted(Combination c, int times = 1);

struct Michelson {
  std::vector<double> x, y, z;  // [Hz], 0 outside [first_valid, last_valid)
  std::size_t first_valid = 0, last_valid = 0;
};

struct Orthogonal {
  std::vector<double> a, e, t;
  std::size_t first_valid = 0, last_valid = 0;
};

// A = (Z − X)/√2, E = (X − 2Y + Z)/√6, T = (X + Y + Z)/√3 (an orthogonal map).
Orthogonal aet(const Michelson& m);

// Six per-link inputs for TDI (η, or any per-link quantity such as a TTL regressor). An empty
// span is a link that is identically zero (its terms cost nothing).
struct LinkInputs {
  PerMosa<std::span<const double>> link;
  dsp::ValidRange valid = all_samples;
};
LinkInputs inputs_of(const LinkSeries& s);

// X, Y, Z for a set of delays (which must outlive the object; 43 distinct chains), evaluated on
// many input sets: evaluate() computes each chain's shift and Lagrange weights once per call and
// applies them to every set, so pass the full readout and all regressors together.
class MichelsonTdi {
 public:
  explicit MichelsonTdi(const Delays& d, const Options& opt = {});
  explicit MichelsonTdi(const Delays&&, const Options& = {}) = delete;
  Michelson operator()(const LinkInputs& eta) const;
  // recycled: outputs of an earlier call whose series are reused (PreparedCombination::evaluate).
  std::vector<Michelson> evaluate(std::span<const LinkInputs> etas,
                                  std::vector<Michelson> recycled = {}) const;
  const PreparedCombination& prepared() const { return xyz_; }

 private:
  PreparedCombination xyz_;
};

// From beatnotes: η, then X, Y, Z.
Michelson michelson(const Beatnotes& b, const Delays& d, const Options& opt = {});

}  // namespace ttlsim::tdi
