#include "inference/assembly.hpp"

#include <algorithm>
#include <span>
#include <vector>

#include "core/error.hpp"
#include "core/page_advice.hpp"

namespace ttlsim::inference {

namespace {

// One way of stacking TDI columns: the filter and the channel basis.
struct Stacking {
  const Filter* filter;
  Basis basis;
};

// The 3N × cols.size() stacked matrices of the filtered, cropped columns, one per stacking, filled
// a few columns at a time. With free_outputs each group's TDI outputs are freed as it goes
// (returned to the system at once: the matrices' fresh pages would otherwise come on top of
// them); else they are kept for the next TDI pass to recycle.
std::vector<Eigen::MatrixXd> stack_matrices(std::span<tdi::Michelson> cols, std::span<const Stacking> how,
                                            const Segment& seg, bool free_outputs) {
  std::vector<Eigen::MatrixXd> a(how.size());
  for (auto& m : a) {
    m.resize(Eigen::Index(3 * seg.fit_size()), Eigen::Index(cols.size()));
    core::advise_huge_pages(m.data(), std::size_t(m.size()) * sizeof(double));
  }
  constexpr std::size_t group = 4;  // 12 series: three full lanes of dsp::sosfiltfilt
  for (std::size_t j = 0; j < cols.size(); j += group) {
    const std::size_t g = std::min(group, cols.size() - j);
    for (std::size_t i = 0; i < how.size(); ++i)
      stack_columns_into(std::span<const tdi::Michelson>(cols.data() + j, g), *how[i].filter, seg,
                         how[i].basis, a[i], Eigen::Index(j));
    if (!free_outputs) continue;
    for (std::size_t k = j; k < j + g; ++k) cols[k] = tdi::Michelson{};
    core::release_free_heap();  // else the freed outputs stay resident beside the growing matrices
  }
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
  // Two TDI passes, each followed by its filtering, so that at most three 3N × 24 matrices and
  // one pass's TDI outputs coexist (peak memory): (1) the true-rate columns and the readout,
  // band-passed and kept; (2) the DWS columns, band-passed into A (factorised in place, then
  // projecting pass 1's) and low-passed for the subtraction residual, both from the same TDI
  // outputs. Each pass evaluates all its input sets in one call (each chain's weights once per
  // pass); pass 2 writes into pass 1's output series (no fresh pages to fault in and zero).
  const tdi::MichelsonTdi tdi(d, in.tdi_options);
  const Filter bp = band_pass(in.filter, d.fs);
  std::optional<RegressorInputs> dws(std::in_place, *in.dws, d, in.tdi_options);
  Segment seg;
  Eigen::VectorXd s;
  std::optional<Eigen::MatrixXd> a_true;
  std::vector<tdi::Michelson> cols;
  {
    std::optional<RegressorInputs> truth;
    if (in.truth) truth.emplace(*in.truth, d, in.tdi_options);
    // The valid range common to all 49 outputs: that of an empty set whose input valid range is
    // the intersection of theirs (the chains trim every input range the same way).
    tdi::LinkInputs probe;
    probe.valid = in.readout.valid;
    for (std::size_t k = 0; k < n_coeff; ++k) {
      probe.valid = dsp::intersect(probe.valid, dws->valid(k));
      if (truth) probe.valid = dsp::intersect(probe.valid, truth->valid(k));
    }
    std::vector<tdi::LinkInputs> sets;
    if (truth)
      for (std::size_t k = 0; k < n_coeff; ++k) sets.push_back(truth->column(k));
    sets.push_back(in.readout);
    sets.push_back(probe);
    cols = tdi.evaluate(sets);
    truth.reset();
    seg = plan_segment(in.filter, n, d.fs, in.t_start, common_valid({&cols.back(), 1}));
    s = stack(cols[cols.size() - 2], bp, seg, in.basis);
    if (in.truth) {
      const Stacking how[] = {{&bp, in.basis}};
      a_true.emplace(std::move(stack_matrices(std::span(cols).first(n_coeff), how, seg, false).front()));
    }
  }
  core::release_free_heap();  // pass 1's freed true-rate inputs
  std::optional<LinearModel> model;
  std::optional<SubtractionResidual> res;
  {
    cols = tdi_columns(tdi, *dws, {}, std::move(cols));
    dws.reset();
    const Filter lp = low_pass(residual_lowpass_order, residual_lowpass_hz, d.fs, true);
    std::vector<Stacking> how = {{&bp, in.basis}};
    if (in.residual) how.push_back({&lp, Basis::xyz});  // the residual is always in X, Y, Z
    std::vector<Eigen::MatrixXd> a = stack_matrices(cols, how, seg, true);
    cols.clear();
    model.emplace(std::move(a.front()));
    if (in.residual) res.emplace(std::move(a.back()));
  }
  std::optional<double> sigma;
  std::optional<ReadoutModel> rm;
  if (a_true) {  // S(C) = S_0 + A_true·C
    sigma = sigma_inst(s);
    rm.emplace(*model, s, std::move(*a_true));
  } else {
    rm.emplace(*model, s);
  }
  a_true.reset();
  model->release_projection();  // every readout is projected: the Householder vectors can go
  return FitProblem{seg, std::move(*model), std::move(*rm), sigma, std::move(res)};
}

}  // namespace ttlsim::inference
