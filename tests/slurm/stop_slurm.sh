#!/usr/bin/env bash
# Stops the cluster start_slurm.sh started in DIR (slurmd, then slurmctld),
# waiting up to 10 s for each to exit; munged is left running (shared).
dir=${1:?usage: stop_slurm.sh STATE_DIR}
for p in slurmd slurmctld; do
  f="$dir/$p.pid"
  [ -f "$f" ] || continue
  pid=$(cat "$f")
  kill "$pid" 2>/dev/null || continue
  for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
done
exit 0
