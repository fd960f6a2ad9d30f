#!/usr/bin/env bash
# The default job: install, build, and simulate the paper-sim landing, writing its
# time trace to out/paper-sim/trace.csv and printing the result.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DISBS_BUILD_TESTS=OFF -DISBS_BUILD_BENCH=OFF
mkdir -p out/paper-sim
./build/cli/isbs simulate --scenario paper-sim --trace out/paper-sim/trace.csv
