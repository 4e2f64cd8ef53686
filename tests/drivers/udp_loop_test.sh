#!/usr/bin/env bash
# Host client and robot-side controller as two processes over the UDP transport on loopback:
#  1. 1 kHz for 2 s: every setpoint sent is applied, none lost, repeated, reordered or stale;
#  2. kill -9 the host mid-stream: the node vents within its 150 ms watchdog and says why.
set -u
probe="$1"
base=$((40000 + ($$ % 5000) * 2))
node_url="udp:127.0.0.1:$((base + 1))@$base"
host_url="udp:127.0.0.1:$base@$((base + 1))"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0

"$probe" node "$node_url" 3 > "$dir/node1" &
node=$!
sleep 0.2
"$probe" host "$host_url" 2 1000 > "$dir/host1"
wait "$node"
cat "$dir/host1" "$dir/node1"
field() { sed -n "s/.*\b$2=\([^ ]*\).*/\1/p" "$1" | tail -1; }
sent=$(field "$dir/host1" command_frames)
for k in lost repeated sequence checksum order_errors; do
  v=$(field "$dir/node1" $k)
  if [ "$v" != 0 ]; then echo "FAIL: node $k=$v (want 0)"; fail=1; fi
done
if [ "$(field "$dir/node1" accepted)" != "$sent" ] || [ "${sent:-0}" -lt 3000 ]; then
  echo "FAIL: node accepted $(field "$dir/node1" accepted) of $sent frames sent"; fail=1
fi

"$probe" node "$node_url" 3 > "$dir/node2" &
node=$!
sleep 0.2
"$probe" host "$host_url" 10 1000 > /dev/null &
host=$!
sleep 1.2
kill -9 "$host"
wait "$host" 2>/dev/null
wait "$node"
cat "$dir/node2"
vent=$(grep -m1 '^VENT' "$dir/node2")
after=$(echo "$vent" | sed -n 's/.*after_last_host_frame_us=\([0-9]*\).*/\1/p')
# 150 ms watchdog + 1 ms node tick + up to 9 ms for the scheduler on a loaded 2-core CI machine
if [ -z "$after" ] || [ "$after" -gt 160000 ]; then
  echo "FAIL: node did not vent within 150 ms of the host's last frame: '$vent'"; fail=1
fi
case "$vent" in *"host heartbeat lost"*|*"command timeout"*) ;; *) echo "FAIL: vent reason: $vent"; fail=1 ;; esac
[ "$fail" = 0 ] && echo "PASS"; true
exit "$fail"
