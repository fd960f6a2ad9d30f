#!/usr/bin/env bash
# The default job: install, build, and run the smoke campaign (300 landings with
# faults and a runway mix on two configurations), ending in a report to open in a
# browser: out/smoke/report.html (and runs.csv, summary.json, junit.xml beside it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DISBS_BUILD_TESTS=OFF -DISBS_BUILD_BENCH=OFF
./build/cli/isbs run campaigns/smoke.toml --out out/smoke
echo "Open the report: $(pwd)/out/smoke/report.html"
