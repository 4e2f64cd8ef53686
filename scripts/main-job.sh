#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job. Until the closed-loop demo exists the main
# job is the example swimmers of conventions.md evaluated against their anchor values, then the
# simulated set end to end (plant + actuate over CAN and LCM running a gait plan).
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
