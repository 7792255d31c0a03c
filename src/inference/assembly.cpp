#include "inference/assembly.hpp"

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
  const tdi::MichelsonTdi tdi(d, in.tdi_options);
  const RegressorInputs dws(*in.dws, d, in.tdi_options);
  std::vector<tdi::LinkInputs> extra;
  std::optional<RegressorInputs> truth;
  if (in.truth) {
    truth.emplace(*in.truth, d, in.tdi_options);
    for (std::size_t k = 0; k < n_coeff; ++k) extra.push_back(truth->column(k));
  }
  extra.push_back(in.readout);
  const std::vector<tdi::Michelson> all = tdi_columns(tdi, dws, extra);
  const Segment seg = plan_segment(in.filter, n, d.fs, in.t_start, common_valid(all));
  const Filter bp = band_pass(in.filter, d.fs);
  const std::span<const tdi::Michelson> cols(all.data(), n_coeff);
  LinearModel model(stack_columns(cols, bp, seg, in.basis));
  const Eigen::VectorXd s = stack(all.back(), bp, seg, in.basis);
  std::optional<double> sigma;
  std::optional<ReadoutModel> rm;
  if (in.truth) {
    sigma = sigma_inst(s);
    rm.emplace(
        model, s,
        stack_columns(std::span<const tdi::Michelson>(all.data() + n_coeff, n_coeff), bp, seg, in.basis));
  } else {
    rm.emplace(model, s);
  }
  std::optional<SubtractionResidual> res;
  if (in.residual) res.emplace(cols, low_pass(residual_lowpass_order, residual_lowpass_hz, d.fs, true), seg);
  return FitProblem{seg, std::move(model), std::move(*rm), sigma, std::move(res)};
}

}  // namespace ttlsim::inference
