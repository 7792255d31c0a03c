#include "inference/assembly.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace ttlsim::inference {

FitProblem assemble(const FitInputs& in) {
  if (!in.dws || !in.delays) throw InputError("inference: DWS rates and delays are required");
  const tdi::Delays& d = *in.delays;
  const std::size_t n = d.size();
  for (Mosa m : all_mosas)
    if (!in.readout.link[m].empty() && in.readout.link[m].size() != n)
      throw InputError("inference: readout link " + std::string(name(m)) + " has " +
                       std::to_string(in.readout.link[m].size()) + " samples, the delays have " +
                       std::to_string(n));
  // TDI of every input set in one call (each chain's weights once); the 43 chains' shift and
  // Doppler series and the regressor inputs are freed before the filtering.
  std::vector<tdi::Michelson> all;
  {
    const tdi::MichelsonTdi tdi(d, in.tdi_options);
    const RegressorInputs dws(*in.dws, d, in.tdi_options);
    std::vector<tdi::LinkInputs> extra;
    std::optional<RegressorInputs> truth;
    if (in.truth) {
      truth.emplace(*in.truth, d, in.tdi_options);
      for (std::size_t k = 0; k < n_coeff; ++k) extra.push_back(truth->column(k));
    }
    extra.push_back(in.readout);
    all = tdi_columns(tdi, dws, extra);
  }
  const Segment seg = plan_segment(in.filter, n, d.fs, in.t_start, common_valid(all));
  const Filter bp = band_pass(in.filter, d.fs);
  const auto rows = Eigen::Index(3 * seg.fit_size()), cols = Eigen::Index(n_coeff);
  // Filter, crop and stack the TDI outputs a few columns at a time, freeing each group (peak
  // memory: the outputs of all 49 sets would otherwise sit beside the stacked matrices).
  constexpr std::size_t group = 4;  // 12 series: three full lanes of dsp::sosfiltfilt
  auto fill = [&](std::size_t first, const Filter& f, Basis b, Eigen::MatrixXd& m, const Filter* f2,
                  Eigen::MatrixXd* m2) {
    for (std::size_t j = 0; j < n_coeff; j += group) {
      const std::span<const tdi::Michelson> g(all.data() + first + j, std::min(group, n_coeff - j));
      stack_columns_into(g, f, seg, b, m, Eigen::Index(j));
      if (f2) stack_columns_into(g, *f2, seg, Basis::xyz, *m2, Eigen::Index(j));
      for (std::size_t k = 0; k < g.size(); ++k) all[first + j + k] = tdi::Michelson{};
    }
  };
  // DWS columns: band-passed into A and, for the subtraction residual, low-passed (always X, Y, Z).
  Eigen::MatrixXd a(rows, cols), a_lp;
  if (in.residual) {
    const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, d.fs, true);
    a_lp.resize(rows, cols);
    fill(0, bp, in.basis, a, &lp, &a_lp);
  } else {
    fill(0, bp, in.basis, a, nullptr, nullptr);
  }
  const Eigen::VectorXd s = stack(all.back(), bp, seg, in.basis);
  all.back() = tdi::Michelson{};
  Eigen::MatrixXd a_true;
  if (in.truth) {
    a_true.resize(rows, cols);
    fill(n_coeff, bp, in.basis, a_true, nullptr, nullptr);
  }
  all.clear();
  LinearModel model(a);
  a = Eigen::MatrixXd();
  std::optional<double> sigma;
  std::optional<ReadoutModel> rm;
  if (in.truth) {
    sigma = sigma_inst(s);
    rm.emplace(model, s, std::move(a_true));
  } else {
    rm.emplace(model, s);
  }
  std::optional<SubtractionResidual> res;
  if (in.residual) res.emplace(std::move(a_lp));
  return FitProblem{seg, std::move(model), std::move(*rm), sigma, std::move(res)};
}

}  // namespace ttlsim::inference
