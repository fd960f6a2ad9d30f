#!/usr/bin/env bash
# The installed package works for another CMake project: `cmake --install` the build
# into a prefix, build tests/consumer against it with find_package(isbs), and check
# that its landing stops where `isbs simulate` says, to the last digit.
# Usage: tests/consumer_builds.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/tests/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
got=$("$work/build/consumer")
want=$("$work/prefix/bin/isbs" simulate --json | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["stop_distance_m"]))')
[ "$got" = "$want" ] || { echo "consumer: stop distance $got, isbs simulate: $want"; exit 1; }
echo "find_package(isbs) consumer built and stops at $got m, as isbs simulate"
