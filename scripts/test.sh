#!/usr/bin/env bash
# The whole test suite: install, build (tests and benchmarks), run every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DISBS_BUILD_TESTS=ON -DISBS_BUILD_BENCH=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
