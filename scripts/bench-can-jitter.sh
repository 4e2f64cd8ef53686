#!/usr/bin/env bash
# Command-stream jitter over the UDP transport on loopback: the host client streams to the
# robot-side controller (two processes) at 200 Hz and 1 kHz; prints each tick's lateness against
# its schedule (p50, p99, max) and whether every setpoint arrived. Usage:
#   scripts/bench-can-jitter.sh [BUILD_DIR=build/release] [SECONDS=5] [RUNS=3]
# (over vcan the same numbers come from the kernel test: ctest -L kernel -V | grep stream_)
set -euo pipefail
build=${1:-build/release}
seconds=${2:-5}
runs=${3:-3}
probe=$build/tests/drivers/can_probe
echo "| stream | run | ticks | frames sent | applied | lost | p50 us | p99 us | max us |"
echo "|---|---|---|---|---|---|---|---|---|"
for rate in 200 1000; do
  for run in $(seq 1 "$runs"); do
    base=$((47000 + run * 10 + rate % 7))
    "$probe" node "udp:127.0.0.1:$((base + 1))@$base" $((seconds + 1)) > /tmp/jitter-node.$$ &
    node=$!
    sleep 0.3
    host=$("$probe" host "udp:127.0.0.1:$base@$((base + 1))" "$seconds" "$rate")
    wait $node
    f() { echo "$1" | sed -n "s/.*\b$2=\([^ ]*\).*/\1/p"; }
    n=$(cat /tmp/jitter-node.$$ | grep '^node')
    echo "| UDP ${rate} Hz | $run | $(f "$host" ticks) | $(f "$host" command_frames) | $(f "$n" accepted) | $(f "$n" lost) | $(f "$host" p50_us) | $(f "$host" p99_us) | $(f "$host" max_us) |"
  done
done
rm -f /tmp/jitter-node.$$
