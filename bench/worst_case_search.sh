#!/bin/bash
# The worst case `stewartlab search` finds against the worst of a random Monte Carlo study with
# five times its evaluations, on the robustness study's box, for the TSMC prototype's final error
# and ITSE (X + Y + Z): docs/validation/worst-case-search.md records a run.
#
#   bench/worst_case_search.sh [BUILD_DIR] [BUDGET] [PLANT]
#   default: build 200 task_space (the random study then has 1000 trials)
#
# Both use the study's seed; the search holds trial 0's velocity noise for every evaluation
# (common random numbers) while each random trial draws its own.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
budget=${2:-200}
plant=${3:-task_space}
cli=$build/apps/stewartlab
study=studies/robustness.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
random_trials=$((5 * budget))

echo "revision $(git rev-parse --short HEAD), $(date -u +%Y-%m-%dT%H:%MZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
"$cli" study "$study" --plant "$plant" --controllers tsmc_prototype --trials "$random_trials" \
  --timeseries 0 --out "$tmp/random.h5" --quiet > /dev/null 2> "$tmp/random.err"
for objective in final_error itse; do
  "$cli" search "$study" --law tsmc_prototype --objective "$objective" --budget "$budget" \
    --plant "$plant" --out "$tmp/search-$objective.h5" --quiet > "$tmp/search-$objective.txt" \
    2> "$tmp/search-$objective.err"
done
/usr/bin/python3 - "$tmp" "$budget" "$random_trials" <<'PY'
import sys
import h5py

tmp, budget, random_trials = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])


def worst(path, objective):
    with h5py.File(path, "r") as f:
        g = f["runs/tsmc_prototype"]
        ok = g["status"][:] == 0
        if objective == "final_error":
            values = g["max_abs_error_final"][:, :3].max(axis=1)
        else:
            values = g["itse"][:, :3].sum(axis=1)
        failed = int((~ok).sum())
        k = int(values[ok].argmax())
        return values[ok][k], int(f["trials/id"][:][ok][k]), len(values), failed


print(f"| objective | random: worst of {random_trials} (trial) | search: worst of {budget} "
      "evaluations (trial) | search / random |")
print("|---|---|---|---|")
for objective, units in (("final_error", "m"), ("itse", "m^2 s")):
    r, rt, rn, rf = worst(f"{tmp}/random.h5", objective)
    s, st, sn, sf = worst(f"{tmp}/search-{objective}.h5", objective)
    print(f"| {objective} ({units}) | {r:.4g} ({rt}; {rf} failed of {rn}) | {s:.4g} ({st}; "
          f"{sf} failed of {sn}) | {s / r:.3g} |")
PY
