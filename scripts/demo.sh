#!/usr/bin/env bash
# The main job, the first quick-start command: sets up (scripts/setup.sh), runs the paper study
# (studies/paper.toml: the TSMC prototype, robust nonlinear and CTSMC laws plus two baselines on
# the Simbody plant) into results/paper.h5, prints its ITSE table beside the paper's Table 1,
# and writes the report (report/paper/index.html: Fig. 2, Fig. 3 and Table 1 reproduced).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p results
build=${BUILD_DIR:-build}
echo
echo "== the paper study: stewartlab study studies/paper.toml --out results/paper.h5 =="
"$build/apps/stewartlab" study studies/paper.toml --out results/paper.h5 --overwrite
echo
echo "== its report =="
apps/report/stewartlab-report results/paper.h5 --out report/paper
