#include "tdi/michelson.hpp"

#include <cmath>
#include <stdexcept>

namespace ttlsim::tdi {

namespace {
Combination eta(int i, int j) { return input(index(mosa_of(i, j))); }

Mosa permute(Mosa m, int times) {
  int i = sc_of(m), j = remote_sc_of(m);
  for (int t = 0; t < times; ++t) {
    i = i % 3 + 1;
    j = j % 3 + 1;
  }
  return mosa_of(i, j);
}
}  // namespace

Combination michelson_x() {
  const Combination a1 = eta(1, 2) + delayed(chain("12"), eta(2, 1));
  const Combination a2 = eta(1, 3) + delayed(chain("13"), eta(3, 1));
  const Combination r1 = a1 + delayed(chain("121"), a2);
  const Combination r2 = delayed(chain("131"), a1) + a2;
  return (delayed(chain("13121"), r1) - r1) - (delayed(chain("12131"), r2) - r2);
}

Combination permuted(Combination c, int times) {
  for (Term& t : c.terms) {
    for (Mosa& m : t.chain) m = permute(m, times);
    if (t.input >= n_mosa) throw std::invalid_argument("permuted: input is not a link index");
    t.input = index(permute(mosa_at(t.input), times));
  }
  return c.simplify();
}

Orthogonal aet(const Michelson& m) {
  const std::size_t n = m.x.size();
  if (m.y.size() != n || m.z.size() != n) throw std::invalid_argument("aet: X, Y, Z differ in length");
  Orthogonal o{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), m.first_valid,
               m.last_valid};
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0), s3 = std::sqrt(3.0);
  for (std::size_t k = 0; k < n; ++k) {
    o.a[k] = (m.z[k] - m.x[k]) / s2;
    o.e[k] = (m.x[k] - 2.0 * m.y[k] + m.z[k]) / s6;
    o.t[k] = (m.x[k] + m.y[k] + m.z[k]) / s3;
  }
  return o;
}

LinkInputs inputs_of(const LinkSeries& s) {
  LinkInputs in;
  for (Mosa m : all_mosas) in.link[m] = s.link[m];
  in.valid = s.valid;
  return in;
}

namespace {
std::vector<Combination> xyz() {
  const Combination x = michelson_x();
  return {x, permuted(x, 1), permuted(x, 2)};
}
}  // namespace

MichelsonTdi::MichelsonTdi(const Delays& d, const Options& opt) : xyz_(xyz(), d, opt) {}

std::vector<Michelson> MichelsonTdi::evaluate(std::span<const LinkInputs> etas,
                                              std::vector<Michelson> recycled) const {
  std::vector<InputSet> sets(etas.size());
  for (std::size_t s = 0; s < etas.size(); ++s) {
    sets[s].series.assign(etas[s].link.begin(), etas[s].link.end());
    sets[s].valid = etas[s].valid;
  }
  std::vector<std::vector<double>> pool;
  for (Michelson& m : recycled)
    for (std::vector<double>* v : {&m.x, &m.y, &m.z})
      if (!v->empty()) pool.push_back(std::move(*v));
  recycled.clear();
  auto r = xyz_.evaluate(sets, std::move(pool));
  std::vector<Michelson> out(r.size());
  for (std::size_t s = 0; s < r.size(); ++s)
    out[s] = {std::move(r[s].out[0]), std::move(r[s].out[1]), std::move(r[s].out[2]), r[s].valid.first,
              r[s].valid.last};
  return out;
}

Michelson MichelsonTdi::operator()(const LinkInputs& eta) const {
  return std::move(evaluate(std::span<const LinkInputs>(&eta, 1)).front());
}

Michelson michelson(const Beatnotes& b, const Delays& d, const Options& opt) {
  const LinkSeries eta = intermediate_variables(b, d, opt);
  return MichelsonTdi(d, opt)(inputs_of(eta));
}

}  // namespace ttlsim::tdi
