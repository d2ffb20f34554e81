#!/usr/bin/env bash
# Installs the Debian 12 packages rotkit's build and tests need (idempotent); with --peers
# also the peer libraries of the accuracy report; with --png librsvg2-bin (rsvg-convert, for
# the PNG output of rotkit draw/plot; the SVG and the tests need nothing).
# Run as root (or through sudo). The list is the single source for README and CI.
set -euo pipefail
packages=(
  build-essential cmake clang libclang-rt-14-dev   # compilers; clang for sanitizers and libFuzzer
  libeigen3-dev                                    # the library's scalar core's one dependency
  libxsimd-dev libsleef-dev                        # the batch engine: SIMD lanes, vector sin/cos/atan2
  libcli11-dev                                     # the rotkit CLI's argument parser
  libfast-float-dev                                # the rotkit CLI's exact number parsing (CSV, values)
  libgtest-dev librapidcheck-dev                   # unit and property tests
  libceres-dev                                     # autodiff tests (ceres::Jet) and the Ceres manifold
  libbenchmark-dev                                 # the speed benchmark (bench/speed, Google Benchmark)
  python3                                          # the CLI tests (standard library only)
  python3-dev pybind11-dev python3-pybind11        # the Python module (python/, built when found)
  python3-numpy python3-scipy python3-pytest       # its tests (tests/python: scipy 1.10 is the reference)
  python3-dask python3-distributed                 # its Dask test and example
  python3-setuptools python3-venv python3-pip      # `pip install --no-build-isolation .` in a venv
)
# --peers: the other libraries the accuracy report compares against (optional: the report
# builds and runs with any subset of them, and CI runs it on rotkit alone).
if [ "${1:-}" = "--peers" ]; then
  packages+=(liborocos-kdl-dev libglm-dev python3-numpy python3-scipy python3-transforms3d)
fi
# --png: rsvg-convert, for the PNGs of `rotkit draw/plot --png` (optional: the SVG needs
# nothing, and the tests skip the PNG checks without it).
for arg in "$@"; do
  if [ "$arg" = "--png" ]; then packages+=(librsvg2-bin); fi
done
# Installed for this machine's architecture (or for all): an arm64 copy from the cross build's
# multiarch packages (scripts/install-cross-deps.sh) does not count.
arch=$(dpkg --print-architecture)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status} ${Architecture}\n' "$p" 2>/dev/null |
    grep -qE "^install ok installed ($arch|all)$" || missing+=("$p:$arch")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
