#!/usr/bin/env bash
# What every command costs before it does anything, in a private network namespace (run as root):
#   scripts/bench-startup.sh [BUILD_DIR=build/release] [RUNS=20] [BASELINE_BUILD_DIR]
# Whole processes, medians of RUNS: hyperfine for --help, evaluate (two-mode example, N = 100)
# and can send (UDP transport, to loopback); bench_startup (from BUILD_DIR) for estop from exec
# to the ESTOP message's receipt by a listener; the nodes' resident memory, read from /proc
# while they run a plan, and as their NODE_STATUS reports it. With a baseline build (an older
# checkout, say) every row is measured for it too, as a second column.
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
build=${1:-build/release}
runs=${2:-20}
baseline=${3:-}
cd "$(dirname "$0")/.."
source scripts/lcm-netns.sh
probe=$build/benchmarks/bench_startup

# One column: "name<TAB>value" lines for the build in $1.
measure() {
  local sb=$1/swimbench
  hyperfine -N -w 3 -r "$runs" --export-json "$dir/h.json" \
    -n "swimbench --help" "$sb --help" \
    -n "swimbench evaluate two-mode, N = 100" "$sb evaluate examples/two_mode_low_re.json --segments 100" \
    -n "swimbench can send udp:..." "$sb can send udp:127.0.0.1:29131@29130 123#DEADBEEF" > /dev/null
  python3 -c '
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    print("%s\t%.1f ms" % (r["command"], r["median"] * 1e3))' "$dir/h.json"
  printf 'swimbench --help, peak resident memory\t%s\n' \
    "$(/usr/bin/time -f '%M' "$sb" --help 2>&1 > /dev/null | tail -1 | awk '{printf "%.1f MB", $1 / 1024}')"
  "$probe" estop "$sb" "$runs" | sed -n 's/^| \(.*\) | .* | median \(.*\) |$/\1\t\2/p'
  "$sb" plant --can udp:127.0.0.1:29101@29100 --config examples/plant.yaml --seconds 6 2> /dev/null &
  local plant=$!
  "$sb" actuate --can udp:127.0.0.1:29100@29101 --config examples/actuate.yaml --seconds 6 2> /dev/null &
  local actuate=$!
  sleep 1
  "$sb" plan examples/serpenoid_low_re_a6.5.json --period 1.0 > /dev/null
  "$probe" memory 3 | sed -n 's/^| \(.*\) | \(.*\) |$/\1\t\2/p'
  for n in plant actuate; do
    local pid=${!n}
    printf '%s node, resident memory (/proc VmRSS)\t%s\n' "$n" \
      "$(awk '/VmRSS/ {printf "%.1f MB", $2 / 1024}' "/proc/$pid/status")"
  done
  wait
}

measure "$build" > "$dir/now.tsv"
if [ -n "$baseline" ]; then
  measure "$baseline" > "$dir/before.tsv"
  echo "| measured | $build | $baseline |"
  echo "|---|---|---|"
  awk -F'\t' 'NR == FNR { b[$1] = $2; next } { printf "| %s | %s | %s |\n", $1, $2, ($1 in b) ? b[$1] : "--" }' \
    "$dir/before.tsv" "$dir/now.tsv"
else
  echo "| measured | $build |"
  echo "|---|---|"
  awk -F'\t' '{ printf "| %s | %s |\n", $1, $2 }' "$dir/now.tsv"
fi
