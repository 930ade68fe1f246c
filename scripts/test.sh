#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite. The second quick-start command, and
# what CI runs. With STEWARTLAB_SANITIZERS=1 (CI sets it) it then builds the project once more
# in build-sanitize/ under AddressSanitizer and UndefinedBehaviorSanitizer and runs the suite
# there too; any finding fails the run. Each stage's wall time is printed (CI's budget is
# 30 minutes for the builds and tests).
set -euo pipefail
cd "$(dirname "$0")/.."
stage_start=$SECONDS
stage_done() {
  echo "test.sh: $1 took $((SECONDS - stage_start)) s (total $SECONDS s)"
  stage_start=$SECONDS
}
scripts/setup.sh
stage_done "setup and the optimised build"
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
stage_done "the suite"
if [[ ${STEWARTLAB_SANITIZERS:-0} == 1 ]]; then
  sanitize_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
  BUILD_DIR=$sanitize_dir STEWARTLAB_SANITIZE=1 scripts/setup.sh
  stage_done "the sanitizer build"
  ASAN_OPTIONS=abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$sanitize_dir" --output-on-failure -j"$(nproc)"
  stage_done "the suite under the sanitizers"
fi
