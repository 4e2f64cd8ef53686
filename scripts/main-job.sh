#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job: `swimbench demo`, the closed-loop experiment
# against the simulated plant with a configured mismatch (the model's two-mode optimum, then
# identification, re-optimisation and measured refinement; summary table and HTML report).
# Then, shorter, the example swimmers against their anchor values and the simulated set as
# separate processes over CAN and LCM (plant, actuate, tracker), which needs root for its own
# network namespace. Arguments go to `swimbench demo` (--out DIR, --trials N).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
echo "== swimbench demo"
./build/release/swimbench demo "$@"
echo
echo "== the example swimmers against conventions.md's anchors (swimbench examples)"
./build/release/swimbench examples
echo
echo "== the simulated robot as separate processes over CAN and LCM (scripts/sim-demo.sh)"
if [ "$(id -u)" -eq 0 ]; then
  scripts/sim-demo.sh build/release
else
  echo "skipped: the demo makes its own network namespace, which needs root"
fi
