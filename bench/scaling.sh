#!/bin/bash
# Runs per second of one study three ways, in one bench run: one process with one thread, one
# process with two threads, and `mpirun -n 2` (one thread per rank); and the scaling efficiency
# of the last two against the first (speed-up / 2). Each way runs REPEATS times (median taken).
#
#   bench/scaling.sh [BUILD_DIR] [STUDY] [TRIALS] [REPEATS]
#   default: build tests/data/short-study.toml (Simbody plant, two controllers) 24 3
#
# Wall time: on a machine shared with other work the figure measures the others too, so the
# load average is printed beside it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
study=${2:-tests/data/short-study.toml}
trials=${3:-24}
repeats=${4:-3}
cli=$build/apps/stewartlab
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

calc() { /usr/bin/python3 -c "print($1)"; }

# "wall cpu" seconds (cpu: user + system of the process and its children, the ranks included),
# the run of median wall time among REPEATS.
measure() {
  local rows=()
  for _ in $(seq "$repeats"); do
    local TIMEFORMAT='%R %U %S' t
    t=$({ time "$@" --out "$tmp/r.h5" --overwrite >/dev/null 2>&1; } 2>&1)
    read -r wall user sys <<<"$t"
    rows+=("$wall $(calc "$user + $sys")")
  done
  printf '%s\n' "${rows[@]}" | sort -g | sed -n "$(((repeats + 1) / 2))p"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
one=$(measure "$cli" study "$study" --trials "$trials" --threads 1)
# The controllers, as the study resolved them (an `extends` chain included): the file's.
controllers=$(/usr/bin/python3 -c "import h5py,sys; print(len(h5py.File(sys.argv[1])['runs']))" \
  "$tmp/r.h5")
runs=$((trials * controllers))
echo "study $study, $trials trials x $controllers controllers = $runs runs; median of $repeats"
threads=$(measure "$cli" study "$study" --trials "$trials" --threads 2)
ranks=$(measure mpirun -n 2 --oversubscribe "$cli" study "$study" --trials "$trials" --threads 1)
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
# efficiency: speed-up over one thread / 2 (wall time: what a quiet 2-core machine shows);
# CPU efficiency: one thread's CPU time / this way's (the overhead alone; with idle cores and
# perfect balance the efficiency reaches it).
printf '%-28s %8s %10s %11s %8s %15s\n' "way" "wall s" "runs/s" "efficiency" "CPU s" "CPU efficiency"
read -r one_wall one_cpu <<<"$one"
for row in "1 process, 1 thread:$one" "1 process, 2 threads:$threads" \
    "mpirun -n 2, 1 thread each:$ranks"; do
  name=${row%%:*}
  read -r wall cpu <<<"${row##*:}"
  eff=$(calc "$one_wall / $wall / 2")
  [ "$name" = "1 process, 1 thread" ] && eff=1
  printf '%-28s %8.2f %10.2f %11.2f %8.2f %15.2f\n' "$name" "$wall" "$(calc "$runs / $wall")" \
    "$eff" "$cpu" "$(calc "$one_cpu / $cpu")"
done
