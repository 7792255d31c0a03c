#include "tdi/intermediary.hpp"

namespace ttlsim::tdi {

namespace {
Combination in(Beatnote b, Mosa m, double f = 1.0) { return input(beatnote_input(b, m), f); }
}  // namespace

Combination xi_combination(Mosa ij) {
  const Mosa ji = distant(ij);
  return in(Beatnote::isi, ij) + 0.5 * (in(Beatnote::rfi, ij) - in(Beatnote::tmi, ij)) +
         0.5 * delayed({ij}, in(Beatnote::rfi, ji) - in(Beatnote::tmi, ji));
}

Combination eta_combination(Mosa ij) {
  if (is_left(ij)) {
    const Mosa ji = distant(ij), jk = adjacent(ji);
    return xi_combination(ij) + 0.5 * delayed({ij}, in(Beatnote::rfi, ji) - in(Beatnote::rfi, jk));
  }
  const Mosa ik = adjacent(ij);
  return xi_combination(ij) + 0.5 * (in(Beatnote::rfi, ik) - in(Beatnote::rfi, ij));
}

LinkSeries intermediate_variables(const Beatnotes& b, const Delays& d, const Options& opt, bool eta) {
  std::vector<Combination> combos;
  for (Mosa m : all_mosas) combos.push_back(eta ? eta_combination(m) : xi_combination(m));
  const PreparedCombination prepared(std::move(combos), d, opt);
  InputSet set;
  set.series.resize(3 * n_mosa);
  for (Mosa m : all_mosas) {
    set.series[beatnote_input(Beatnote::isi, m)] = b.isi[m];
    set.series[beatnote_input(Beatnote::rfi, m)] = b.rfi[m];
    set.series[beatnote_input(Beatnote::tmi, m)] = b.tmi[m];
  }
  auto r = prepared.evaluate(set);
  LinkSeries out;
  for (Mosa m : all_mosas) out.link[m] = std::move(r.out[index(m)]);
  out.valid = r.valid;
  return out;
}

}  // namespace ttlsim::tdi
