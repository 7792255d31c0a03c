#pragma once
// Running one work unit on one rank: simulate once (with retries), then analyse each of its
// tasks (with retries). Any exception, non-finite required result or exceeded time budget makes
// the task (or, for simulate, every task of the unit) a failed record carrying the message and its
// FailureClass (campaign/record.hpp); a failed bulk-file write is an environment failure. The
// campaign goes on.
#include <cstddef>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "campaign/record.hpp"

namespace ttlsim::campaign {

struct ExecuteOptions {
  int retries = 0;
  double time_budget = 0;  // s per simulate() and per analyse(); 0 = unlimited
  int run = 1;             // invocation number recorded in each record
  int worker = 0;          // rank recorded in each record
  // Where bulk arrays go (campaign/bulk_store.hpp); empty: requested arrays are computed and dropped.
  std::string results_path;
  // Keep the requested arrays in TaskRecord::result too (campaign replay compares them).
  bool keep_bulk = false;
};

std::vector<TaskRecord> execute_unit(const Plan& plan, const WorkUnit& unit,
                                     const std::vector<std::size_t>& task_ids, const TaskPipeline& pipeline,
                                     const ExecuteOptions& options);

// Empty when the required fields (c_true, every c_hat, rms, rms_eta, rms_phi) are finite,
// otherwise a message naming the first offending field.
std::string non_finite_field(const pipeline::TaskResult& r);

}  // namespace ttlsim::campaign
