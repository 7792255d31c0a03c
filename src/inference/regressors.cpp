#include "inference/regressors.hpp"

#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ttlsim::inference {

namespace {
constexpr double scale = -constants::nu0 / constants::c;  // −ν0/c [Hz·s/m]

void check_length(std::span<const double> x, std::size_t n, const char* what, Mosa m) {
  if (x.size() != n)
    throw InputError(std::string("regressors: ") + what + "/" + std::string(name(m)) + " has " +
                     std::to_string(x.size()) + " samples, the delays have " + std::to_string(n));
}
}  // namespace

RateViews::RateViews(const AngleRates& r) {
  for (Mosa m : all_mosas) {
    eta[m] = r.eta[m];
    phi[m] = r.phi[m];
  }
}

RegressorInputs::RegressorInputs(const RateViews& rates, const tdi::Delays& d, const tdi::Options& opt)
    : n_(d.size()) {
  for (std::size_t k = 0; k < n_coeff; ++k) {
    const CoeffId id = coeff_id(k);
    const std::span<const double> x = id.angle == Angle::eta ? rates.eta[id.mosa] : rates.phi[id.mosa];
    check_length(x, n_, id.angle == Angle::eta ? "eta_rate" : "phi_rate", id.mosa);
    if (id.side == Side::rx) {
      series_[k].assign(x.begin(), x.end());
      valid_[k] = {0, n_};
    } else {
      dsp::Shifted s = tdi::doppler_delay(d, tdi::Chain{link_of(id)}, x, opt);
      series_[k] = std::move(s.y);
      valid_[k] = s.valid;
    }
    for (double& v : series_[k]) v *= scale;
  }
}

tdi::LinkInputs RegressorInputs::column(std::size_t k) const {
  tdi::LinkInputs in;
  in.link[link_of(coeff_id(k))] = series_[k];
  in.valid = valid_[k];
  return in;
}

std::vector<tdi::Michelson> tdi_columns(const tdi::MichelsonTdi& tdi, const RegressorInputs& in,
                                        std::span<const tdi::LinkInputs> extra,
                                        std::vector<tdi::Michelson> recycled) {
  std::vector<tdi::LinkInputs> sets;
  sets.reserve(n_coeff + extra.size());
  for (std::size_t k = 0; k < n_coeff; ++k) sets.push_back(in.column(k));
  sets.insert(sets.end(), extra.begin(), extra.end());
  return tdi.evaluate(sets, std::move(recycled));
}

tdi::LinkSeries ttl_readout(const RegressorInputs& true_rates, const Coefficients& c) {
  tdi::LinkSeries out;
  out.valid = {0, true_rates.size()};
  for (Mosa m : all_mosas) out.link[m].assign(true_rates.size(), 0.0);
  for (std::size_t k = 0; k < n_coeff; ++k) {
    if (c[k] == 0.0) continue;
    std::vector<double>& y = out.link[link_of(coeff_id(k))];
    const std::span<const double> x = true_rates.series(k);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += c[k] * x[i];
    out.valid = dsp::intersect(out.valid, true_rates.valid(k));
  }
  return out;
}

}  // namespace ttlsim::inference
