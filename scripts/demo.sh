#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: the first quick-start command.
# For now: the model at its home pose, and a short demo of the nominal terms at a moving state.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cli=${BUILD_DIR:-build}/apps/stewartlab
echo
echo "== stewartlab model at the home pose =="
"$cli" model --pose 0,0,2,0,0,0
echo
echo "== moving through x = 0.2 m, alpha = 0.1 rad with rates 0.5 m/s, 0.3 rad/s (JSON, leg rates) =="
"$cli" model --pose 0.2,0,2,0.1,0,0 --rate 0.5,0,0,0.3,0,0 --json | grep -A7 '"leg_rates"'
