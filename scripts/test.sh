#!/usr/bin/env bash
# The whole test suite, exactly as CI runs it: installs missing Debian packages, then
# builds and runs every test (unit + property tests, CLI, examples, install/consumer check),
# then the accuracy report built with long double = double, then the whole suite cross-built
# for aarch64 and run under qemu-user, then the same tests under ASan + UBSan, then every fuzz
# target for a bounded time.
#
# ROTKIT_QUICK=1 skips the sanitizer and fuzzing stages (the release suite only).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage prints its wall time, so that CI's 45-minute budget can be watched stage by stage.
stage() {
  local start=$SECONDS
  "$@"
  echo "== test.sh: '$*' took $((SECONDS - start)) s (total $SECONDS s)"
}
stage bash scripts/install-deps.sh
stage cmake --workflow --preset release
if [ "${ROTKIT_QUICK:-0}" != 1 ]; then
  stage bash scripts/test-accuracy-ld64.sh  # cmake --preset ld64: the accuracy report, -mlong-double-64
  stage bash scripts/test-aarch64.sh        # cmake --workflow --preset aarch64, under qemu-aarch64-static
  stage bash scripts/test-sanitizers.sh     # cmake --workflow --preset asan
  stage bash scripts/run-fuzzers.sh         # fuzz/: 20 s per target, 2 at a time
fi
