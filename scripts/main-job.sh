#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job. Until the closed-loop demo exists the main
# job is the example swimmers of conventions.md evaluated against their anchor values.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
./build/release/swimbench examples "$@"
