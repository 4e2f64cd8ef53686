#!/usr/bin/env bash
# Runs a command RUNS times with a CPU hog pinned to one core (a busy loop at normal priority),
# and prints one line per run (exit status, minutes, the tests ctest names as failed) and how
# many runs passed: how the test suite behaves on a machine that is busy with something else.
#   scripts/under-load.sh RUNS COMMAND...
#   scripts/under-load.sh 5 scripts/test.sh
#   scripts/under-load.sh 3 ctest --preset release --parallel 2
# Exit status 0 when every run passed. Each run's output is kept in under-load-N.log.
set -uo pipefail
runs=${1:?usage: under-load.sh RUNS COMMAND...}
shift
[ "$#" -gt 0 ] || { echo "usage: under-load.sh RUNS COMMAND..." >&2; exit 2; }
sh -c 'while :; do :; done' &
hog=$!
trap 'kill "$hog" 2>/dev/null' EXIT
taskset -pc 0 "$hog" > /dev/null
passed=0
for i in $(seq 1 "$runs"); do
  start=$SECONDS
  "$@" > "under-load-$i.log" 2>&1
  rc=$?
  failed=$(sed -n '/The following tests FAILED/,$ s/^[[:space:]]*[0-9]* - \([^ ]*\).*/\1/p' "under-load-$i.log" | tr '\n' ' ')
  printf "run %d: exit %d, %.1f min%s\n" "$i" "$rc" "$(awk -v s=$((SECONDS - start)) 'BEGIN { print s / 60 }')" \
    "${failed:+, failed: $failed}"
  [ "$rc" -eq 0 ] && passed=$((passed + 1))
done
echo "$passed of $runs runs passed with a CPU hog on core 0 ($(nproc) cores)"
[ "$passed" -eq "$runs" ]
