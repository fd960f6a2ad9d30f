#!/usr/bin/env bash
# Installs every Debian package isbs needs to build, test and benchmark.
# Idempotent; the machines run as root. Nothing is downloaded at build time.
set -euo pipefail

packages=(
  build-essential cmake git
  libeigen3-dev libboost-dev libboost-math-dev
  catch2 libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
  librandom123-dev
  openmpi-bin libopenmpi-dev   # mpirun -np N isbs run …
  chromium        # renders report.html in the tests
  time            # /usr/bin/time for bench/memory.sh
  python3 libxml2-utils   # the fault-tree test: xmllint against the Open-PSA schema
  pybind11-dev python3-dev python3-numpy   # the Python module (python/)
  python3-pytest python3-openturns python3-matplotlib python3-pandas   # its tests and examples
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
