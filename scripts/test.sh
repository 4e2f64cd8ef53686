#!/usr/bin/env bash
# Sets everything up, builds with warnings as errors, and runs every test under ctest; then the
# same tests again in the debug build with AddressSanitizer and UBSan.
# Environment: SWIMBENCH_SKIP_SANITIZERS=1 skips the sanitizer pass; CTEST_ARGS adds ctest options
# (for example CTEST_ARGS="-L unit").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs="$(nproc)"
# The plant grader's searches (hundreds of simulated trials each) are cached by content: inside
# the build tree, so the tests never write to $HOME and both passes share one search per plant.
export SWIMBENCH_CACHE_DIR="${SWIMBENCH_CACHE_DIR:-$PWD/build/cache}"

scripts/build.sh ci
ctest --preset ci --parallel "$jobs" ${CTEST_ARGS:-}

if [ "${SWIMBENCH_SKIP_SANITIZERS:-0}" != "1" ]; then
  scripts/build.sh debug
  ctest --preset debug --parallel "$jobs" ${CTEST_ARGS:-}
fi
