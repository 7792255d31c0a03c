#include "inference/assembly.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/page_advice.hpp"

namespace ttlsim::inference {

namespace {

// The 3N × cols.size() stacked matrix of the filtered, cropped columns, filled a few columns at a
// time and freeing each group's TDI outputs as it goes (returned to the system at once: the
// matrix's fresh pages would otherwise come on top of them).
Eigen::MatrixXd stack_and_free(std::vector<tdi::Michelson>& cols, const Filter& f, const Segment& seg,
                               Basis b) {
  Eigen::MatrixXd a(Eigen::Index(3 * seg.fit_size()), Eigen::Index(cols.size()));
  core::advise_huge_pages(a.data(), std::size_t(a.size()) * sizeof(double));
  constexpr std::size_t group = 4;  // 12 series: three full lanes of dsp::sosfiltfilt
  for (std::size_t j = 0; j < cols.size(); j += group) {
    const std::size_t g = std::min(group, cols.size() - j);
    stack_columns_into(std::span<const tdi::Michelson>(cols.data() + j, g), f, seg, b, a, Eigen::Index(j));
    for (std::size_t k = j; k < j + g; ++k) cols[k] = tdi::Michelson{};
    core::release_free_heap();  // else the freed outputs stay resident beside the growing matrix
  }
  cols.clear();
  return a;
}

}  // namespace

FitProblem assemble(const FitInputs& in) {
  if (!in.dws || !in.delays) throw InputError("inference: DWS rates and delays are required");
  const tdi::Delays& d = *in.delays;
  const std::size_t n = d.size();
  for (Mosa m : all_mosas)
    if (!in.readout.link[m].empty() && in.readout.link[m].size() != n)
      throw InputError("inference: readout link " + std::string(name(m)) + " has " +
                       std::to_string(in.readout.link[m].size()) + " samples, the delays have " +
                       std::to_string(n));
  // Three TDI passes, each followed by its filtering, so that at most two 3N × 24 matrices and
  // one pass's TDI outputs coexist (peak memory): (1) the DWS columns band-passed into A, which
  // is factorised in place; (2) the true-rate columns and the readout, projected and dropped;
  // (3) the DWS columns again, low-passed for the subtraction residual. Each pass evaluates all
  // its input sets in one call (each chain's weights once per pass).
  const tdi::MichelsonTdi tdi(d, in.tdi_options);
  const Filter bp = band_pass(in.filter, d.fs);
  Segment seg;
  std::optional<LinearModel> model;
  std::optional<RegressorInputs> truth;
  if (in.truth) truth.emplace(*in.truth, d, in.tdi_options);
  {
    const RegressorInputs dws(*in.dws, d, in.tdi_options);
    // The valid range common to all 49 outputs: that of an empty set whose input valid range is
    // the intersection of theirs (the chains trim every input range the same way).
    tdi::LinkInputs probe;
    probe.valid = in.readout.valid;
    for (std::size_t k = 0; k < n_coeff; ++k) {
      probe.valid = dsp::intersect(probe.valid, dws.valid(k));
      if (truth) probe.valid = dsp::intersect(probe.valid, truth->valid(k));
    }
    std::vector<tdi::Michelson> cols = tdi_columns(tdi, dws, {&probe, 1});
    seg = plan_segment(in.filter, n, d.fs, in.t_start, common_valid({&cols.back(), 1}));
    cols.pop_back();
    model.emplace(stack_and_free(cols, bp, seg, in.basis));
  }
  core::release_free_heap();  // pass 1's freed TDI outputs, before pass 2 allocates its own
  std::optional<double> sigma;
  std::optional<ReadoutModel> rm;
  {
    std::vector<tdi::LinkInputs> sets;
    if (truth)
      for (std::size_t k = 0; k < n_coeff; ++k) sets.push_back(truth->column(k));
    sets.push_back(in.readout);
    std::vector<tdi::Michelson> cols = tdi.evaluate(sets);
    truth.reset();
    const Eigen::VectorXd s = stack(cols.back(), bp, seg, in.basis);
    cols.pop_back();
    if (in.truth) {  // S(C) = S_0 + A_true·C
      sigma = sigma_inst(s);
      rm.emplace(*model, s, stack_and_free(cols, bp, seg, in.basis));
    } else {
      rm.emplace(*model, s);
    }
  }
  model->release_projection();  // every readout is projected: the Householder vectors can go
  core::release_free_heap();    // pass 2's freed TDI outputs, before pass 3 allocates its own
  std::optional<SubtractionResidual> res;
  if (in.residual) {
    const RegressorInputs dws(*in.dws, d, in.tdi_options);
    std::vector<tdi::Michelson> cols = tdi_columns(tdi, dws);
    const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, d.fs, true);
    res.emplace(stack_and_free(cols, lp, seg, Basis::xyz));  // always X, Y, Z
  }
  return FitProblem{seg, std::move(*model), std::move(*rm), sigma, std::move(res)};
}

}  // namespace ttlsim::inference
