#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job: `swimbench demo` on the elastic plant, the
# closed-loop experiment against a soft body whose shape comes from its actuators, its stiffness
# and the water (the model's two-mode optimum, then identification, re-optimisation and measured
# refinement, graded against the plant's own optimum; summary table and HTML report). Then the
# same loop on the rigid-segment plant with a configured mismatch, the example swimmers against
# their anchor values, and the simulated set as separate processes over CAN and LCM (plant,
# actuate, tracker), which needs root for its own network namespace. Arguments go to the first
# `swimbench demo` (--out DIR, --trials N).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
echo "== the closed loop on the elastic plant (swimbench demo --config examples/elastic-demo.yaml)"
./build/release/swimbench demo --config examples/elastic-demo.yaml "$@"
echo
echo "== the closed loop on the rigid-segment plant with a configured mismatch (swimbench demo)"
./build/release/swimbench demo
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
