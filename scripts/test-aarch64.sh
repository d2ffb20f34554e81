#!/usr/bin/env bash
# The aarch64 stage of the test suite: installs Debian's cross toolchain, qemu-user and the
# arm64 libraries (scripts/install-cross-deps.sh), cross-builds everything with the aarch64
# preset (cmake/toolchains/aarch64-linux-gnu.cmake) and runs the whole ctest suite under
# qemu-aarch64-static (CMAKE_CROSSCOMPILING_EMULATOR): unit and property tests with the batch
# engine on its scalar and NEON tiers, the CLI suites, the examples, the accuracy report
# (--quick) and the cross-tier comparison. Then the NEON tier's output of that comparison is
# compared byte for byte with the x86 FMA tiers' output of the release build, when present.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-cross-deps.sh
cmake --workflow --preset aarch64
if [ -d build/release/tests/tiers/tier-digests ]; then
  bash scripts/compare-tier-digests.sh build/release/tests/tiers/tier-digests build/aarch64/tests/tiers/tier-digests
fi
