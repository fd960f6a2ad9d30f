#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (with
# float-cast-overflow; any finding aborts the test), in ./build-sanitize. Leaks in
# Open MPI's own libraries are suppressed by tests/lsan.supp; nothing of isbs is. The
# MPI test runs with leak detection off: Open MPI unloads its plugins before exit, so
# LeakSanitizer sees their allocations as "<unknown module>" that no suppression can
# name (address and undefined-behaviour checks stay on there too).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DISBS_SANITIZE=ON -DISBS_BUILD_BENCH=OFF "$@"
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS="abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp"
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -E '^mpi-'
# Built without MPI there are none, and ctest -R finding none is not a failure.
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --test-dir build-sanitize --output-on-failure -R '^mpi-'

