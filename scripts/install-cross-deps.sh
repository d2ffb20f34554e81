#!/usr/bin/env bash
# Installs what the aarch64 cross build and its tests under qemu-user need, on an x86-64
# Debian 12 machine (idempotent; run as root or through sudo): Debian's cross toolchain, qemu's
# user-mode emulator, and the arm64 copies of the compiled libraries through multiarch (the
# header-only ones, Eigen, xsimd, CLI11, fast_float, come from scripts/install-deps.sh, which
# this runs first). Ceres is not among them: libceres-dev:arm64 cannot be installed beside the
# amd64 one, so the cross build skips its autodiff tests (tests/CMakeLists.txt); nor is Google
# Benchmark: speed is measured on the machine it is about, not under an emulator.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
packages=(
  g++-aarch64-linux-gnu qemu-user-static           # the cross compiler; qemu-aarch64-static runs the tests
  libc6-dev:arm64 libstdc++-12-dev:arm64           # the target's C and C++ libraries (multiarch)
  libsleef-dev:arm64                               # the batch engine's vector sin/cos/atan2 (AdvSIMD)
  libgtest-dev:arm64 librapidcheck-dev:arm64       # unit and property tests
)
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  $SUDO dpkg --add-architecture arm64
  $SUDO apt-get update -q
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
