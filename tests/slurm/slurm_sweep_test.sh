#!/usr/bin/env bash
# The Slurm path of `edflow-vp sweep` on a real single-node cluster (started
# here, stopped at the end): the job array's CSV equals the local one for
# the same sweep, and a resubmission sends only the missing runs.
#   slurm_sweep_test.sh EDFLOW_VP SHARED_DIR      (exit 77: skipped)
set -euo pipefail
tool=${1:?edflow-vp}; shared=${2:?shared dir}
here=$(cd "$(dirname "$0")" && pwd)
for b in /usr/sbin/slurmctld /usr/sbin/slurmd /usr/sbin/munged; do
  [ -x "$b" ] || { echo "SKIPPED: $b is missing (install slurm-wlm and munge: setup.sh)"; exit 77; }
done
command -v sbatch >/dev/null || { echo "SKIPPED: sbatch is missing (slurm-wlm)"; exit 77; }
[ "$(id -u)" = 0 ] || { echo "SKIPPED: starting slurmctld/slurmd needs root"; exit 77; }
if pgrep -x slurmctld >/dev/null; then echo "SKIPPED: a slurmctld is already running here"; exit 77; fi

work=$(mktemp -d /tmp/edflow_slurm_test.XXXXXX)
cleanup() { "$here/stop_slurm.sh" "$work/cluster"; rm -rf "$work"; }
trap cleanup EXIT
SLURM_CONF=$("$here/start_slurm.sh" "$work/cluster")
export SLURM_CONF

for name in local slurm; do
  cat > "$work/$name.toml" <<TOML
[sweep]
results = "$name.results"
[input]
recording = "data/davis346-sample.aedat4"
[[axis]]
name = "match.npc[0]"
values = [3, 2]
[[axis]]
name = "edflow.fifo.abmof_input"
values = [30, 70]
[[axis]]
name = "input.time_scale"
values = [1, 2]
[pareto]
"latency.p99_us" = "min"
"output.flow_vectors" = "max"
TOML
done
fail() { echo "FAIL: $*"; for f in "$work"/slurm.results/slurm/*/task_*.log; do echo "== $f"; cat "$f"; done; exit 1; }

"$tool" sweep -q "$work/local.toml" --shared-dir "$shared" >/dev/null || fail "the local sweep"
out=$("$tool" sweep "$work/slurm.toml" --shared-dir "$shared" --slurm --chunk 3 --wait --mem 500M --time 00:05:00) \
  || fail "the Slurm sweep: $out"
echo "$out"
grep -q "8 to submit in 3 array tasks" <<<"$out" || fail "expected 8 runs in 3 tasks"
cmp "$work/local.results/sweep.csv" "$work/slurm.results/sweep.csv" || fail "the Slurm CSV differs from the local one"

# Resuming: two results lost, only those two go to the cluster.
ls "$work"/slurm.results/*.json | head -2 | xargs rm
out=$("$tool" sweep "$work/slurm.toml" --shared-dir "$shared" --slurm --wait) || fail "the resubmission: $out"
grep -q "6 already in .*, 2 to submit in 2 array tasks" <<<"$out" || fail "expected 2 runs resubmitted: $out"
"$tool" sweep collect "$work/slurm.toml" --shared-dir "$shared" >/dev/null || fail "collect"
cmp "$work/local.results/sweep.csv" "$work/slurm.results/sweep.csv" || fail "the collected CSV differs"
echo "PASS: Slurm array CSV equals the local sweep's; resubmission ran only the missing runs"
