#pragma once
// The SLURM jobs of a campaign (docs/slurm.md, "Reading status"). `ttlsim slurm submit` and the
// chained jobs of slurm/campaign.sbatch append one line per job to RESULTS.slurm/jobs; their
// state comes from squeue (never sacct: accounting may not be configured).
#include <ostream>
#include <string>
#include <vector>

namespace ttlsim::app {

// The folder beside a results file holding rendered scripts, spec copies, job outputs and the jobs list.
std::string slurm_state_dir(const std::string& results_path);

struct SlurmJob {
  std::string id;
  int chain = 0;          // position in its chain (1 = submitted by `ttlsim slurm submit`)
  std::string submitted;  // UTC time of submission
  std::string state;      // squeue %T (PENDING, RUNNING, COMPLETED, TIMEOUT, ...); "unknown" when squeue no
                          // longer knows it
  std::string elapsed, limit, reason;
};

// Jobs recorded for the campaign, oldest first, with their squeue state (empty: none recorded).
std::vector<SlurmJob> campaign_slurm_jobs(const std::string& results_path);

// Whether a job in this state may still run (pending, running, completing, suspended...).
bool slurm_job_active(const std::string& state);

// "SLURM jobs" section of `ttlsim campaign status`: nothing when the campaign has no recorded jobs.
void print_slurm_jobs(const std::string& results_path, std::ostream& out);

// Run a program (searched in PATH) with arguments; stdout and stderr captured separately.
struct CommandResult {
  int exit_code = -1;  // −1: could not start or killed by a signal
  std::string out, err;
};
CommandResult run_command(const std::vector<std::string>& argv);

}  // namespace ttlsim::app
