#!/usr/bin/env bash
# The actuate node's real-time control loop, in a private network namespace: with
# --realtime-priority 20 the kernel must show the node under SCHED_FIFO at priority 20 with its
# memory locked while it streams to the simulated plant (whose controller must then be
# operational: the loop still runs); without CAP_SYS_NICE and with no real-time limit the node
# must refuse to start (exit 1, the reason on stderr) rather than run on the normal scheduler;
# an out-of-range priority is bad input (exit 2).
# Usage: actuate_realtime_test.sh SWIMBENCH EXAMPLES_DIR [locked|unchecked]
# (unchecked: a sanitizer build, whose AddressSanitizer turns mlockall into a no-op)
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2 memory=${3:-locked}
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
fail=0
"$swimbench" plant --can udp:127.0.0.1:29951@29950 --config "$examples/plant.yaml" --seconds 4 \
  2> "$dir/plant.err" &
"$swimbench" actuate --can udp:127.0.0.1:29950@29951 --config "$examples/actuate.yaml" \
  --seconds 3 --realtime-priority 20 2> "$dir/actuate.err" &
actuate=$!
sleep 1.5
# /proc/PID/stat after the command's closing parenthesis: field 40 rt_priority, 41 policy
# (1 = SCHED_FIFO), counted from the pid.
read -r prio policy < <(sed 's/.*) //' "/proc/$actuate/stat" | awk '{ print $38, $39 }')
locked=$(awk '/^VmLck:/ { print $2 }' "/proc/$actuate/status")
echo "actuate: policy $policy, priority $prio, $locked kB locked"
[ "$policy" = 1 ] && [ "$prio" = 20 ] || { echo "FAIL: not SCHED_FIFO at 20"; fail=1; }
if [ "$memory" = locked ]; then
  [ "${locked:-0}" -gt 0 ] || { echo "FAIL: no memory locked"; fail=1; }
fi
wait "$actuate" || { echo "FAIL: actuate exited $?"; cat "$dir/actuate.err"; fail=1; }
grep -q "control loop under SCHED_FIFO at priority 20" "$dir/actuate.err" ||
  { echo "FAIL: no word of the real-time loop"; cat "$dir/actuate.err"; fail=1; }
grep "tick lateness" "$dir/actuate.err" || { echo "FAIL: no tick lateness line"; fail=1; }
grep -q "client streaming" "$dir/actuate.err" ||
  { echo "FAIL: the real-time node never streamed"; cat "$dir/actuate.err"; fail=1; }
wait || true

set +e
(ulimit -r 0; exec setpriv --inh-caps=-sys_nice --bounding-set=-sys_nice -- "$swimbench" actuate \
   --can udp:127.0.0.1:29960@29961 --config "$examples/actuate.yaml" --seconds 2 \
   --realtime-priority 20) > "$dir/refused.out" 2> "$dir/refused.err"
rc=$?
set -e
echo "without CAP_SYS_NICE: exit $rc: $(tail -n 1 "$dir/refused.err")"
[ "$rc" = 1 ] || { echo "FAIL: exit $rc, want 1"; fail=1; }
grep -q "SCHED_FIFO at priority 20: Operation not permitted (needs root, CAP_SYS_NICE" \
  "$dir/refused.err" || { echo "FAIL: no reason"; cat "$dir/refused.err"; fail=1; }
grep -q "streaming" "$dir/refused.err" && { echo "FAIL: the refused node streamed"; fail=1; }

set +e
"$swimbench" actuate --can udp:127.0.0.1:29960@29961 --config "$examples/actuate.yaml" \
  --realtime-priority 100 > "$dir/range.out" 2> "$dir/range.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "realtime-priority" "$dir/range.err" ||
  { echo "FAIL: priority 100 gave exit $rc"; cat "$dir/range.err"; fail=1; }
[ "$fail" = 0 ] && echo "PASS"
exit "$fail"
