#!/usr/bin/env bash
# `ttlsim slurm submit` checks before it queues: an invalid spec, a bad time limit, a resume with
# nothing to resume or a second submission over an existing campaign fail with exit code 2 and a
# message naming the problem, and nothing is queued or written. --dry-run renders a valid script.
source "$(dirname "$0")/lib.sh"
start_cluster
cd "$WORK" || exit 1

# expect_bad <stderr regex> <args...>: exit code 2, the message, no job queued, no RESULTS.slurm.
expect_bad() {
  local re=$1 rc=0
  shift
  "$TTLSIM" slurm submit "$@" >out.txt 2>err.txt || rc=$?
  [ "$rc" = 2 ] || fail "submit $*: exit $rc, expected 2; stderr: $(cat err.txt)"
  grep -Eq -- "$re" err.txt || fail "submit $*: stderr does not match '$re': $(cat err.txt)"
  [ ! -s out.txt ] || fail "submit $*: printed '$(cat out.txt)' on stdout"
  [ -z "$(squeue -h -o %i)" ] || fail "submit $*: a job was queued: $(squeue)"
  note "refused as expected: $(tail -n 1 err.txt)"
}

write_spec good.toml ok 2 0 "1e-10"
sed '9a synthetic.sleeep = 1' good.toml >unknown_key.toml # line 10, in [base]
write_spec bad_value.toml bad 2 -1 "1e-10"
printf '[campaign]\nname = "x"\nseeds = [\n' >malformed.toml

expect_bad "unknown_key\.toml:10.*synthetic\.sleeep" unknown_key.toml --out r.h5
expect_bad "bad_value\.toml:.*synthetic\.sleep" bad_value.toml --out r.h5
expect_bad "malformed\.toml" malformed.toml --out r.h5
expect_bad "no_such\.toml" no_such.toml --out r.h5
expect_bad "--time 00:01:00 with --drain-seconds 30" good.toml --out r.h5 --time 00:01:00 --drain-seconds 30
expect_bad "--time '90'" good.toml --out r.h5 --time 90
expect_bad "--ntasks 1: counts every MPI rank" good.toml --out r.h5 --nodes 2 --ntasks 1
expect_bad "--resume: .*r\.h5\.journal does not exist" good.toml --out r.h5 --resume
expect_bad "folder .*/nowhere does not exist" good.toml --out nowhere/r.h5
expect_bad "--launcher 'mpiexec'" good.toml --out r.h5 --launcher mpiexec
[ ! -e r.h5.slurm ] || fail "a refused submission wrote r.h5.slurm"

# A campaign already in --out needs --resume.
touch r.h5.journal
expect_bad "a campaign already exists there .*add --resume" good.toml --out r.h5
rm r.h5.journal

# --dry-run: the rendered script, with the options in its #SBATCH lines, valid bash, nothing queued.
"$TTLSIM" slurm submit good.toml --out r.h5 --ntasks 3 --time 00:03:00 --drain-seconds 40 --partition debug \
  --account physics --max-chain 5 --dry-run >dry.sbatch
for line in "#SBATCH --ntasks=3" "#SBATCH --nodes=1" "#SBATCH --time=00:03:00" "#SBATCH --signal=B:USR1@40" \
  "#SBATCH --partition=debug" "#SBATCH --account=physics" "#SBATCH --job-name=ttlsim-ok" "MAX_CHAIN=5" \
  "srun --mpi=pmix \"\$TTLSIM\" campaign run"; do
  grep -qF -- "$line" dry.sbatch || fail "--dry-run output lacks '$line'"
done
grep -q "{{" dry.sbatch && fail "--dry-run output has an unrendered placeholder"
bash -n dry.sbatch || fail "--dry-run output is not valid bash"
[ -z "$(squeue -h -o %i)" ] || fail "--dry-run queued a job"
[ ! -e r.h5.slurm ] || fail "--dry-run wrote r.h5.slurm"
note "--dry-run: OK"
