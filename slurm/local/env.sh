# shellcheck shell=bash
# Source me: point the SLURM commands at a cluster started by slurm/local/start.sh.
#
#   source slurm/local/env.sh [DIR]   # DIR default: the one in ${TMPDIR:-/tmp}/ttlsim-slurm-local.last
#
# Exports SLURM_CONF (sinfo, srun, sbatch, squeue, scancel and the jobs themselves read it; the
# config carries the private munge socket when there is one) and TTLSIM_SLURM_DIR. Drops job
# variables inherited from an enclosing allocation, which would otherwise steer srun/sbatch.
_ttlsim_slurm_dir=${1:-$(cat "${TMPDIR:-/tmp}/ttlsim-slurm-local.last" 2>/dev/null)}
if [ -n "$_ttlsim_slurm_dir" ] && [ -f "$_ttlsim_slurm_dir/env.sh" ]; then
  for _ttlsim_v in $(env | sed -n 's/^\(SLURM_[A-Z_]*\)=.*/\1/p'); do unset "$_ttlsim_v"; done
  . "$_ttlsim_slurm_dir/env.sh"
  unset _ttlsim_v
else
  echo "slurm/local/env.sh: no cluster folder '${_ttlsim_slurm_dir}' (run slurm/local/start.sh first)" >&2
fi
unset _ttlsim_slurm_dir
