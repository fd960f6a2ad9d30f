#!/usr/bin/env bash
# `mpirun -np 2` and `-np 3` give the same outputs as one process (outside
# provenance), at any lane width, and an interrupted MPI campaign resumes to the same bytes.
# Usage: tests/mpi_equals_single.sh ISBS_EXECUTABLE CAMPAIGN_FILE LONG_CAMPAIGN_FILE WORK_DIR
# (the long campaign is the one interrupted: it must outlast the first block; "-" skips that part)
set -euo pipefail
isbs=$1 campaign=$2 long=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
mpi=(mpirun --allow-run-as-root --oversubscribe)
strip() { sed '/"provenance"/,/},/d' "$1"; }
"$isbs" run "$campaign" --out single >/dev/null 2>&1
for np in 2 3; do
  lanes=(); [ $np = 3 ] && lanes=(--lanes 2)  # the ranks' lane width: the same bytes at any
  "${mpi[@]}" -np $np "$isbs" run "$campaign" --out np$np --threads 1 "${lanes[@]}" >np$np.log 2>&1 ||
    { echo "mpirun -np $np failed:"; grep -v '^runs ' np$np.log; exit 1; }
  cmp single/runs.csv np$np/runs.csv
  cmp single/junit.xml np$np/junit.xml
  cmp single/cutsets.csv np$np/cutsets.csv
  cmp single/fault_trees.xml np$np/fault_trees.xml
  diff <(strip single/summary.json) <(strip np$np/summary.json)
  echo "mpirun -np $np: same runs.csv, junit.xml, cutsets.csv, fault_trees.xml and summary.json as one process"
done
[ "$long" != "-" ] || exit 0
# Interrupt rank 0 once the first block is in the checkpoint, then resume.
"$isbs" run "$long" --out long >/dev/null 2>&1
"${mpi[@]}" -np 2 "$isbs" run "$long" --out cut --threads 1 >cut.log 2>&1 &
pid=$!
for i in $(seq 3000); do
  [ -s cut/checkpoint.bin ] && [ "$(stat -c %s cut/checkpoint.bin)" -gt 64 ] && break
  sleep 0.01
done
kill -INT $pid
status=0; wait $pid || status=$?
if [ -f cut/runs.csv ]; then
  echo "the campaign finished before the interrupt took effect; resume not exercised"; exit 1
fi
[ "$status" -ne 0 ] || { echo "interrupted mpirun exited 0"; exit 1; }
"${mpi[@]}" -np 2 "$isbs" run "$long" --out cut --threads 1 --resume >/dev/null 2>&1
cmp long/runs.csv cut/runs.csv
echo "interrupted (exit $status) and resumed under MPI: same runs.csv"

# A worker that fails (here: rank 1 reads another campaign than rank 0) stops the
# campaign with a message and a failure exit; rank 0 never waits for it.
{ cat "$campaign"; echo "# rank 1's copy, edited"; } > other.toml
set +e
timeout 120 "${mpi[@]}" -np 2 bash -c 'f=$1; [ "$OMPI_COMM_WORLD_RANK" = 1 ] && f=$2; exec "$0" run "$f" --out failing --threads 1' \
  "$isbs" "$campaign" other.toml >failing.log 2>&1
status=$?
set -e
if [ $status -eq 0 ] || [ $status -eq 124 ]; then
  echo "a failing worker: exit $status (want a failure, not success or a hang)"; cat failing.log; exit 1
fi
grep -q "read a different campaign" failing.log || { echo "no different-campaign message"; cat failing.log; exit 1; }
grep -q "a worker failed" failing.log || { echo "no worker-failure message"; cat failing.log; exit 1; }
echo "a failing worker stops the campaign (exit $status) with its message"
