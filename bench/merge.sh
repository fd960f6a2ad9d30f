#!/usr/bin/env bash
# Cost of merging 100 shards of 10^4 runs each (bench/million.toml, t_max 0.5 s):
# runs the shards one after another, then times `isbs merge`.
# Usage: bench/merge.sh [build dir]
set -euo pipefail
build=${1:-build}
work=$(mktemp -d)
campaign="$(cd "$(dirname "$0")" && pwd)/million.toml"
start=$(date +%s%N)
for k in $(seq 1 100); do
  "$build/cli/isbs" run "$campaign" --shard "$k/100" --out "$work/s$k" --threads 2 >/dev/null 2>&1
done
echo "100 shards run in $(( ($(date +%s%N) - start) / 1000000 )) ms"
/usr/bin/time -v "$build/cli/isbs" merge $(for k in $(seq 1 100); do echo "$work/s$k"; done) --out "$work/merged" \
  2>&1 >/dev/null | grep -E "Elapsed \(wall|Maximum resident"
rm -rf "$work"
