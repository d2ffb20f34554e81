#!/usr/bin/env bash
# The whole test suite (unit + property tests, CLI tests) under AddressSanitizer and
# UndefinedBehaviorSanitizer: the `asan` preset (g++, -fsanitize=address,undefined,
# -fno-sanitize-recover=all; leaks detected, any report aborts the test).
#
#   bash scripts/test-sanitizers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --workflow --preset asan
