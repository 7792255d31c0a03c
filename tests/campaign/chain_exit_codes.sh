#!/bin/bash
# The SLURM job script (slurm/campaign.sbatch as `ttlsim slurm submit --dry-run` renders it), run
# outside SLURM with stand-ins for sbatch and scontrol: runner exit 3 (environment failures left)
# queues the next job of the chain; exit 4 (deterministic failures) queues nothing, exits 4 and
# says why.
source "$(dirname "$0")/common.sh"
mkdir bin
cat > bin/sbatch <<'SH'
#!/bin/bash
echo "$*" >> "$WORK_DIR/sbatch.calls"
echo 1002
SH
printf '#!/bin/bash\necho "JobState=RUNNING Reason=None"\n' > bin/scontrol
chmod +x bin/sbatch bin/scontrol
export WORK_DIR=$PWD PATH="$PWD/bin:$PATH" SLURM_JOB_ID=1001 SLURM_NTASKS=2 SLURM_JOB_NODELIST=localhost

run_job() {  # name fail_analyse-of-scenario-1: render, then run the script as SLURM would
  scenario_spec "$1.toml" 4 synthetic.fail_analyse none "$2"
  "$TTLSIM" slurm submit "$1.toml" --out "$PWD/$1.h5" --ntasks 2 --launcher mpirun --time 00:05:00 \
    --drain-seconds 60 --dry-run > "$1.sbatch"
  mkdir -p "$1.h5.slurm"
  cp "$1.toml" "$1.h5.slurm/campaign-1.toml"  # what submit writes beside the results
  set +e
  bash "$1.sbatch" > "$1.out" 2>&1
  RC=$?
  set -e
}

run_job det throw
[ "$RC" -eq 4 ] || { cat det.out; fail "job with deterministic failures exited $RC, expected 4"; }
grep -q "tasks failed deterministically (their inputs fail the same way again): not chaining" det.out ||
  { cat det.out; fail "job did not say why it stops"; }
[ ! -e sbatch.calls ] || fail "a job was queued after deterministic failures: $(cat sbatch.calls)"
echo "ok: exit 4 stops the chain"

run_job env bad_alloc
[ "$RC" -eq 0 ] || { cat env.out; fail "job with environment failures exited $RC, expected 0 (chained)"; }
grep -q "queued job 1002" env.out || { cat env.out; fail "no successor queued"; }
grep -q -- "--dependency=afterany:1001" sbatch.calls || fail "successor not queued after this job"
echo "ok: exit 3 queues the next job"
echo PASS
