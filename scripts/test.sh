#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite. The second quick-start command, and
# what CI runs. With STEWARTLAB_SANITIZERS=1 (CI sets it) it then builds the project once more
# in build-sanitize/ under AddressSanitizer and UndefinedBehaviorSanitizer and runs the suite
# there too; any finding fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
if [[ ${STEWARTLAB_SANITIZERS:-0} == 1 ]]; then
  sanitize_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
  BUILD_DIR=$sanitize_dir STEWARTLAB_SANITIZE=1 scripts/setup.sh
  ASAN_OPTIONS=abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$sanitize_dir" --output-on-failure -j"$(nproc)"
fi
