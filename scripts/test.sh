#!/usr/bin/env bash
# The whole test suite, exactly as CI runs it: installs missing Debian packages, then
# builds and runs every test (unit + property tests, CLI, examples, install/consumer check).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --workflow --preset release
