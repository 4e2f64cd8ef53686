#!/usr/bin/env bash
# What every command costs before it does anything (issue "a lean command line"), in a private
# network namespace (run as root):
#   scripts/bench-startup.sh [BUILD_DIR=build/release] [RUNS=20]
# Whole processes, medians of RUNS: hyperfine for --help, evaluate (two-mode example, N = 100)
# and can send (UDP transport, to loopback); bench_startup for estop from exec to the ESTOP
# message's receipt by a listener, and for the nodes' resident memory from their NODE_STATUS.
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
build=${1:-build/release}
runs=${2:-20}
cd "$(dirname "$0")/.."
source scripts/lcm-netns.sh
sb=$build/swimbench
hyperfine -N -w 3 -r "$runs" --export-json "$dir/h.json" \
  -n "swimbench --help" "$sb --help" \
  -n "swimbench evaluate two-mode, N = 100" "$sb evaluate examples/two_mode_low_re.json --segments 100" \
  -n "swimbench can send udp:..." "$sb can send udp:127.0.0.1:29131@29130 123#DEADBEEF" > /dev/null
python3 - "$dir/h.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    print("| %s | %d runs | median %.1f ms |" % (r["command"], len(r["times"]), r["median"] * 1e3))
PY
for c in "--help" "evaluate examples/two_mode_low_re.json --segments 100"; do
  # shellcheck disable=SC2086
  /usr/bin/time -f "| swimbench ${c%% *}, peak resident memory | %M kB |" "$sb" $c 2>&1 > /dev/null | tail -1
done
"$build/benchmarks/bench_startup" estop "$sb" "$runs"
"$sb" plant --can udp:127.0.0.1:29101@29100 --config examples/plant.yaml --seconds 8 2> "$dir/plant.err" &
"$sb" actuate --can udp:127.0.0.1:29100@29101 --config examples/actuate.yaml --seconds 8 2> "$dir/actuate.err" &
sleep 1
"$sb" plan examples/serpenoid_low_re_a6.5.json --period 1.0 > /dev/null
sleep 1
"$build/benchmarks/bench_startup" memory 3
wait
