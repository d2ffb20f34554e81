#!/usr/bin/env bash
# Installs the Debian 12 packages rotkit's build, tests and benchmarks need (idempotent).
# Run as root (or through sudo). The list is the single source for README and CI.
set -euo pipefail
packages=(
  build-essential cmake ninja-build clang libclang-rt-14-dev   # compilers, sanitizers, libFuzzer
  libeigen3-dev                                    # the library's one dependency
  libcli11-dev                                     # the rotkit CLI's argument parser
  libgtest-dev librapidcheck-dev                   # unit and property tests
  libbenchmark-dev                                 # benchmarks
  python3 python3-numpy python3-scipy python3-transforms3d  # CLI tests, peer accuracy
  liborocos-kdl-dev libceres-dev libglm-dev        # peers in the benchmarks / accuracy report
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
