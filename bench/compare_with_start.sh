#!/usr/bin/env bash
# The shipped campaigns timed side by side with this build's isbs and with the isbs
# of an earlier commit (default d7a4467, the start of the batched-landings work), on
# the same campaign files and threads, one after the other in one run:
#
#   bench/compare_with_start.sh [NEW_ISBS] [START_COMMIT] [CAMPAIGN…]
#
# It builds the start commit's isbs in a temporary clone when needed, prints each
# campaign's wall time with both and the ratio, and checks that this build gives the
# same bytes one landing at a time (--lanes 1) and in its widest lanes. (The start
# commit's numbers differ from today's in their last digits: the elementary functions
# and the Jacobian changed since; the script prints the largest stop-distance difference.)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new=$(realpath "${1:-$here/build/cli/isbs}")
start=${2:-d7a4467}
shift $(( $# > 2 ? 2 : $# ))
campaigns=("$@")
[ ${#campaigns[@]} -gt 0 ] || campaigns=(smoke certification)
threads=2

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
old_dir=${ISBS_START_BUILD:-/tmp/isbs-start-$start}
old=$old_dir/build/cli/isbs
if [ ! -x "$old" ]; then
  echo "building isbs at $start in $old_dir (once) …"
  rm -rf "$old_dir"
  git clone -q "$here" "$old_dir"
  git -C "$old_dir" checkout -q "$start"
  cmake -S "$old_dir" -B "$old_dir/build" -DISBS_BUILD_TESTS=OFF -DISBS_BUILD_BENCH=OFF > /dev/null
  cmake --build "$old_dir/build" --target isbs -j2 > /dev/null
fi

seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1 || true; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }

printf '%-14s %10s %10s %8s %s\n' campaign "start [s]" "now [s]" ratio "same bytes at --lanes 1"
for name in "${campaigns[@]}"; do
  file=$here/campaigns/$name.toml
  t_old=$(seconds "$old" run "$file" --out "$work/old-$name" --threads $threads)
  t_new=$(seconds "$new" run "$file" --out "$work/new-$name" --threads $threads)
  "$new" run "$file" --out "$work/one-$name" --threads $threads --lanes 1 > /dev/null 2>&1 || true
  same=no
  if cmp -s "$work/new-$name/runs.csv" "$work/one-$name/runs.csv" &&
     diff <(sed '/"provenance"/,/}/d' "$work/new-$name/summary.json") \
          <(sed '/"provenance"/,/}/d' "$work/one-$name/summary.json") > /dev/null; then
    same=yes
  fi
  ratio=$(echo "scale=2; $t_old / $t_new" | bc)
  printf '%-14s %10.2f %10.2f %7sx %s\n' "$name" "$t_old" "$t_new" "$ratio" "$same"
  python3 - "$work/old-$name/runs.csv" "$work/new-$name/runs.csv" <<'PY'
import csv, sys
def distances(path):
    with open(path) as f:
        return [float(row["stop_distance_m"]) for row in csv.DictReader(f) if row.get("stop_distance_m")]
old, new = distances(sys.argv[1]), distances(sys.argv[2])
if len(old) == len(new) and old:
    worst = max(abs(a - b) / max(abs(a), 1e-300) for a, b in zip(old, new))
    print(f"  {len(new)} runs; largest relative stop-distance difference to the start commit: {worst:.2e}")
PY
  [ "$same" = yes ] || exit 1
done
