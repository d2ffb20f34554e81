#!/usr/bin/env bash
# The accuracy report built with long double = double (-mlong-double-64, as on MSVC and Apple
# arm64): rotkit's accuracy must not depend on a wider long double. Exits non-zero on a miss.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ld64
cmake --build --preset ld64
# 20 000 samples per family (the default is 100 000): every family and threshold case, in the
# time the CI budget allows; ROTKIT_LD64_ARGS="--samples 100000" for the full run.
build/ld64/bench/accuracy/rotkit_accuracy --no-python ${ROTKIT_LD64_ARGS:---samples 20000}
