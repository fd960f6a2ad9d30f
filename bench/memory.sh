#!/usr/bin/env bash
# Peak resident memory of a 10^6-run campaign (bench/million.toml) on 2 threads.
# Usage: bench/memory.sh [build dir]   (prints GNU time's report; needs /usr/bin/time)
set -euo pipefail
build=${1:-build}
out=$(mktemp -d)
/usr/bin/time -v "$build/cli/isbs" run "$(dirname "$0")/million.toml" --out "$out" --threads 2 2>&1 >/dev/null |
  grep -E "Maximum resident|Elapsed \(wall|runs 1000000/"
ls -la "$out"
rm -rf "$out"
