#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite. The second quick-start command, and
# what CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
