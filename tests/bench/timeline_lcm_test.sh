#!/usr/bin/env bash
# Logs that line up, in a private network namespace: the simulated set under `swimbench launch`
# keeps each node's log (--log-dir), lcm-logger records the session, `swimbench can dump` writes a
# candump -l log; a gait plan, an LCM e-stop and then a CAN e-stop frame. `swimbench timeline` must
# put them in the order they happened, each node's reaction after its cause and within a second
# of it, with every line's time in order.
# Usage: timeline_lcm_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
cat > "$dir/set.yaml" <<YAML
log_dir: $dir/logs
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:29401@29400", --config, $examples/plant.yaml]
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:29400@29401", --config, $examples/actuate.yaml]
YAML
lcm-logger -q "$dir/session.lcm" &
logger=$!
"$swimbench" can dump udp:127.0.0.1:29411@29410 --log "$dir/can.log" --seconds 6 > /dev/null &
"$swimbench" launch "$dir/set.yaml" --seconds 5 > "$dir/launch.out" 2>&1 &
launch=$!
sleep 1
"$swimbench" plan "$examples/serpenoid_low_re_a6.5.json" --period 1.0 --id 7 > /dev/null
sleep 1.5
"$swimbench" estop --reason "timeline test"
sleep 0.3
frame=$("$swimbench" can estop udp:127.0.0.1:29410@29411 | sed 's/.*: //')
wait "$launch"
sleep 0.5
kill "$logger"
wait "$logger" || true
ls "$dir/logs"
"$swimbench" timeline "$dir"/logs/*.log "$dir/session.lcm" "$dir/can.log" \
  --channel GAIT_PLAN --channel ESTOP > "$dir/timeline" 2> "$dir/timeline.err"
cat "$dir/timeline" "$dir/timeline.err"
fail=0
# The line where each event first appears, and its time in microseconds since the epoch.
line_of() { grep -n -m1 -- "$1" "$dir/timeline" | cut -d: -f1; }
utime_of() {
  local stamp; stamp=$(sed -n "$1p" "$dir/timeline" | cut -c1-26)
  echo $(( $(date -u -d "${stamp%.*}" +%s) * 1000000 + 10#${stamp#*.} ))
}
declare -A at
for what in "plant.log .*INFO swimbench plant: controller operational" "session.lcm .*GAIT_PLAN (" \
            "actuate.log .*GAIT_PLAN 7 from" "session.lcm .*ESTOP (" \
            "actuate.log .*WARN swimbench actuate: e-stop from swimbench estop on .*timeline test" \
            "plant.log .*controller stopped (e-stop)" "can.log .*$frame"; do
  n=$(line_of "$what")
  [ -n "$n" ] || { echo "FAIL: '$what' is not in the timeline"; fail=1; continue; }
  at[$what]=$n
done
[ "$fail" -eq 0 ] || exit 1
order=("plant.log .*INFO swimbench plant: controller operational" "session.lcm .*GAIT_PLAN ("
       "actuate.log .*GAIT_PLAN 7 from" "session.lcm .*ESTOP ("
       "actuate.log .*WARN swimbench actuate: e-stop from swimbench estop on .*timeline test"
       "plant.log .*controller stopped (e-stop)" "can.log .*$frame")
# A node's line on a message and lcm-logger's record of it are two receipts of one datagram: on a
# loaded machine the logger is sometimes scheduled later (actuate's line on the plan came 1.1 ms
# before the logger's record once, in a sanitizer build beside a benchmark). Those reactions are
# checked against their cause's time below, within the logger's lateness; every other pair is
# seconds apart and must be in order.
receipt() { [[ "$1" == actuate.log* || "$1" == "plant.log .*controller stopped (e-stop)" ]]; }
for ((i = 1; i < ${#order[@]}; i++)); do
  receipt "${order[i]}" && continue
  a=${at[${order[i-1]}]} b=${at[${order[i]}]}
  [ "$a" -lt "$b" ] || { echo "FAIL: '${order[i]}' (line $b) is not after '${order[i-1]}' (line $a)"; fail=1; }
done
# Causes and reactions within a second: the plan and its acceptance, the e-stop and each node's
# reaction to it (actuate's venting, the plant's stop); a reaction no more than 50 ms before the
# logger's record of its cause.
for pair in "1 2" "3 4" "3 5"; do
  set -- $pair
  ta=$(utime_of "${at[${order[$1]}]}") tb=$(utime_of "${at[${order[$2]}]}")
  d=$((tb - ta))
  echo "${order[$2]%% *} after ${order[$1]%% *}: $d us"
  [ "$d" -ge -50000 ] && [ "$d" -lt 1000000 ] || { echo "FAIL: $d us between them"; fail=1; }
done
cut -c1-27 "$dir/timeline" | sort -c || { echo "FAIL: the timeline is not in time order"; fail=1; }
grep -q "launch.log" "$dir/timeline" || { echo "FAIL: the launcher's own log is not there"; fail=1; }
[ "$fail" -eq 0 ] && echo PASS
