#!/usr/bin/env bash
# Fuzzes with libFuzzer (clang, with AddressSanitizer and UndefinedBehaviorSanitizer)
# for SECONDS (default 600) per target, one target after another, inputs up to 256 KB
# (-max_len; libFuzzer's default of 4,096 bytes is far too short for nesting that
# overflows the stack):
#   fuzz_toml_prescan     the TOML nesting pre-scan, then toml++ on what it lets through
#   fuzz_campaign_parser  the campaign parser and validator
#   fuzz_record_decoder   the record decoder on a checkpoint slot's bytes
# Seeds: every campaign file of the project for the first two, with the long files of
# fuzz/toml_seeds.py for the pre-scan, and TOML's tokens as a dictionary
# (fuzz/toml.dict); slots of real runs of the decoder's campaigns
# (fuzz/fuzz_record_seeds.cpp) for the third. Each target fuzzes in a child process
# that is restarted after a finding (-fork=1 -ignore_crashes=1), so one defect does not
# end its SECONDS. Each corpus grows in build-fuzz/corpus/TARGET; findings (crash-*,
# leak-*, timeout-*, oom-*) land in build-fuzz/findings/TARGET/, the log in
# build-fuzz/logs/TARGET.log (its last "#N:" line counts the executions). Ends with one
# line per target, its executions and this run's findings; exits 1 when a target found
# something.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
targets=(fuzz_toml_prescan fuzz_campaign_parser fuzz_record_decoder)
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DISBS_FUZZ=ON \
      -DISBS_BUILD_TESTS=OFF -DISBS_BUILD_BENCH=OFF
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}" fuzz_record_seeds

corpus=build-fuzz/corpus
for target in "${targets[@]}"; do mkdir -p "$corpus/$target" "build-fuzz/findings/$target" build-fuzz/logs; done
for target in fuzz_toml_prescan fuzz_campaign_parser; do
  cp campaigns/*.toml tests/campaigns/*.toml tests/bad_campaigns/*.toml "$corpus/$target/"
done
python3 fuzz/toml_seeds.py "$corpus/fuzz_toml_prescan"
build-fuzz/fuzz/fuzz_record_seeds "$corpus/fuzz_record_decoder"

# The TOML targets mutate with TOML's delimiters and escapes too (fuzz/toml.dict).
declare -A options=([fuzz_toml_prescan]=-dict=fuzz/toml.dict [fuzz_campaign_parser]=-dict=fuzz/toml.dict
                    [fuzz_record_decoder]=)
status=0
summary=()
for target in "${targets[@]}"; do
  log=build-fuzz/logs/$target.log
  started=$(date +%s)
  build-fuzz/fuzz/"$target" ${options[$target]} -fork=1 -ignore_crashes=1 -max_total_time="$seconds" \
      -max_len=262144 -timeout=10 -rss_limit_mb=4096 -artifact_prefix="build-fuzz/findings/$target/" "$corpus/$target" > "$log" 2>&1 || status=1
  executions=$(grep -o '^#[0-9]*' "$log" | tail -n 1 | tr -d '#')
  summary+=("$target: ${executions:-0} executions, $(find "build-fuzz/findings/$target" -type f -newermt "@$started" | wc -l) new findings")
done
printf '%s\n' "${summary[@]}"
exit "$status"
