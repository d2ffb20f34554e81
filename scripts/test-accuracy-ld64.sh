#!/usr/bin/env bash
# The accuracy report built with long double = double (-mlong-double-64, as on MSVC and Apple
# arm64): rotkit's accuracy must not depend on a wider long double. Exits non-zero on a miss.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ld64
cmake --build --preset ld64
build/ld64/bench/accuracy/rotkit_accuracy --no-python ${ROTKIT_LD64_ARGS:-}
