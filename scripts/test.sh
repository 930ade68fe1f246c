#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the whole test suite. The second quick-start command, and
# what CI runs. With STEWARTLAB_SANITIZERS=1 (CI sets it) it also builds the project once more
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
sanitize_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
if [[ ${STEWARTLAB_SANITIZERS:-0} == 1 ]]; then
  # The sanitizer build runs beside the suite at the lowest priority, so that it takes only the
  # CPU the suite leaves idle (its tests wait on process start-ups, signals and timeouts) and
  # slows no test; it has all of it once the suite is done.
  mkdir -p "$sanitize_dir"
  sanitize_log=$sanitize_dir/build.log
  # Its own process group (setsid), so that a failing suite ends the whole build with it. A new
  # session is also a new scheduling group where Linux groups sessions (autogroup), which would
  # share the CPU equally with the suite whatever its nice value: the group gets nice 19 too.
  BUILD_DIR=$sanitize_dir STEWARTLAB_SANITIZE=1 setsid bash -c \
    'echo 19 2>/dev/null >/proc/self/autogroup; exec nice -n 19 scripts/setup.sh' \
    >"$sanitize_log" 2>&1 &
  sanitize_build=$!
  trap 'kill -- -"$sanitize_build" 2>/dev/null || true' EXIT
fi
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
stage_done "the suite"
if [[ ${STEWARTLAB_SANITIZERS:-0} == 1 ]]; then
  if ! wait "$sanitize_build"; then
    cat "$sanitize_log"
    echo "test.sh: the sanitizer build failed (its log above: $sanitize_log)" >&2
    exit 1
  fi
  trap - EXIT
  tail -n 1 "$sanitize_log"
  stage_done "the rest of the sanitizer build (it started beside the suite)"
  ASAN_OPTIONS=abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$sanitize_dir" --output-on-failure -j"$(nproc)"
  stage_done "the suite under the sanitizers"
fi
