#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job. Until the full closed-loop demo exists the
# main job is the example swimmers of conventions.md evaluated against their anchor values, the
# simulated set end to end (plant + actuate + tracker over CAN and LCM running a gait plan), and a
# closed-loop refinement of that gait on the simulated plant (`swimbench run`, in one process).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
./build/release/swimbench examples "$@"
echo
echo "== the simulated robot running the serpenoid gait (scripts/sim-demo.sh)"
if [ "$(id -u)" -eq 0 ]; then
  scripts/sim-demo.sh build/release
else
  echo "skipped: the demo makes its own network namespace, which needs root"
fi
echo
echo "== closed-loop refinement on the simulated plant (swimbench run examples/refine.yaml)"
exp=$(mktemp -d)/experiment
./build/release/swimbench run examples/refine.yaml --out "$exp"
cat "$exp/summary.json"; echo
