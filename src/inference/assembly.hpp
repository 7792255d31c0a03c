#pragma once
// One simulation prepared for any number of analysis variants (docs/architecture.md,
// "One task"): the DWS regressors, the true-rate regressors and the no-TTL readout through
// ONE TDI evaluation, the App. B band-pass and crop, the QR factorisation and the projected
// readout model S(C) = S_0 + A_true·C. Each coefficient set, estimator and λ then costs 24 × 24 work.
#include <optional>

#include "inference/diagnostics.hpp"
#include "inference/estimators.hpp"
#include "inference/filtering.hpp"
#include "inference/regressors.hpp"
#include "tdi/delays.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::inference {

struct FitInputs {
  std::optional<RateViews> dws;    // DWS rates with readout noise (regressors)
  std::optional<RateViews> truth;  // total MOSA rates without readout noise (TTL term); none:
                                   // `readout` already contains its TTL (no reuse)
  const tdi::Delays* delays = nullptr;
  tdi::LinkInputs readout;  // per-link TDI inputs η of the readout (no TTL when truth is set)
  FilterSpec filter;
  double t_start = 0.0;  // output time of sample 0 [s]
  Basis basis = Basis::xyz;
  tdi::Options tdi_options;
  bool residual = true;  // prepare the subtraction residual (low-pass of 24 columns)
};

struct FitProblem {
  Segment segment;
  LinearModel model;  // projection released (readout below is projected): solve only
  ReadoutModel readout;
  std::optional<double> sigma_inst;  // [Hz] std of the filtered no-TTL readout (with truth only)
  std::optional<SubtractionResidual> residual;
};

// Throws InputError for missing inputs, wrong lengths and windows outside the valid data.
FitProblem assemble(const FitInputs& in);

}  // namespace ttlsim::inference
