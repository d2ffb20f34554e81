#!/usr/bin/env bash
# The whole test suite (unit + property tests, CLI tests) under AddressSanitizer and
# UndefinedBehaviorSanitizer: the `asan` preset (clang, -O1 -g1, -fsanitize=address,undefined,
# -fno-sanitize-recover=all; leaks detected, any report aborts the test). clang rather than
# g++: it compiles this code base under the sanitizers in ~30% less time (CI's budget), and
# the release build stays g++, so both compilers build everything with -Werror.
#
#   bash scripts/test-sanitizers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --workflow --preset asan
