#!/bin/bash
# The worst case `stewartlab search` finds against the worst of a random Monte Carlo study, at
# equal budgets, on the robustness study's box, for each of the paper's laws' final error and
# ITSE (X + Y + Z): docs/validation/worst-case-search.md records a run.
#
#   bench/worst_case_search.sh [BUILD_DIR] [BUDGETS] [PLANT] [LAWS]
#   default: build "50 200 1000" task_space "tsmc_prototype robust_nonlinear ctsmc"
#
# One random study of the largest budget's trials runs every law on the same draws; its first N
# trials are a random study of N (independent draws, `sampling = "random"`). Both use the
# study's seed; the search holds trial 0's velocity noise for every evaluation (common random
# numbers) while each random trial draws its own.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
budgets=${2:-50 200 1000}
plant=${3:-task_space}
laws=${4:-tsmc_prototype robust_nonlinear ctsmc}
cli=$build/apps/stewartlab
study=studies/robustness.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
largest=$(printf '%s\n' $budgets | sort -n | tail -1)

echo "revision $(git rev-parse --short HEAD), $(date -u +%Y-%m-%dT%H:%MZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
"$cli" study "$study" --plant "$plant" --controllers "$(echo $laws | tr ' ' ,)" \
  --trials "$largest" --timeseries 0 --out "$tmp/random.h5" --quiet > /dev/null
for law in $laws; do
  for objective in final_error itse; do
    for budget in $budgets; do
      "$cli" search "$study" --law "$law" --objective "$objective" --budget "$budget" \
        --plant "$plant" --out "$tmp/search-$law-$objective-$budget.h5" --quiet > /dev/null
    done
  done
done
/usr/bin/python3 - "$tmp" "$budgets" "$laws" <<'PY'
import sys

import h5py

tmp, budgets, laws = sys.argv[1], [int(b) for b in sys.argv[2].split()], sys.argv[3].split()
UNITS = {"final_error": "m", "itse": "m^2 s"}


def worst(path, law, objective, first=None):
    """(worst value, its trial, failed runs) over the file's first `first` trials."""
    with h5py.File(path, "r") as f:
        g = f[f"runs/{law}"]
        rows = slice(0, first)
        ok = g["status"][rows] == 0
        if objective == "final_error":
            values = g["max_abs_error_final"][rows, :3].max(axis=1)
        else:
            values = g["itse"][rows, :3].sum(axis=1)
        k = int(values[ok].argmax())
        return values[ok][k], int(f["trials/id"][rows][ok][k]), int((~ok).sum())


print("| law | objective | budget N | random: worst of N (trial; failed) | search: worst of N "
      "(trial; failed) | search / random |")
print("|---|---|---|---|---|---|")
for law in laws:
    for objective in UNITS:
        for n in budgets:
            r, rt, rf = worst(f"{tmp}/random.h5", law, objective, n)
            s, st, sf = worst(f"{tmp}/search-{law}-{objective}-{n}.h5", law, objective)
            print(f"| {law} | {objective} ({UNITS[objective]}) | {n} | {r:.4g} ({rt}; {rf}) | "
                  f"{s:.4g} ({st}; {sf}) | {s / r:.3g} |")
PY
