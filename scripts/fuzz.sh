#!/usr/bin/env bash
# Fuzzes the campaign parser with libFuzzer (clang, with AddressSanitizer and
# UndefinedBehaviorSanitizer) for SECONDS (default 600), starting from every campaign
# file of the project. Findings (crash-*, leak-*, timeout-*) land in build-fuzz/findings.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DISBS_FUZZ=ON \
      -DISBS_BUILD_TESTS=OFF -DISBS_BUILD_BENCH=OFF
cmake --build build-fuzz -j "$(nproc)" --target fuzz_campaign_parser
mkdir -p build-fuzz/corpus build-fuzz/findings
cp campaigns/*.toml tests/campaigns/*.toml tests/bad_campaigns/*.toml build-fuzz/corpus/
cd build-fuzz
./fuzz/fuzz_campaign_parser -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix=findings/ -print_final_stats=1 corpus
