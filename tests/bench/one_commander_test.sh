#!/usr/bin/env bash
# One commander at a time at the actuate node, in a private network namespace: while a GAIT_PLAN
# from `swimbench plan` runs, a `swimbench run --nodes sim` trial is refused by the node (counted
# in ACTUATOR_STATUS, the plan's source named as the commander) and the trial does not start
# (recorded invalid with the reason, no e-stop: the plan keeps driving the robot).
# Usage: one_commander_test.sh SWIMBENCH EXAMPLES_DIR PYTHON_TYPES DECODER
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2 types=$3 decoder=$4
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
cat > "$dir/exp.yaml" <<YAML
plant: $examples/plant.yaml
actuate: $examples/actuate.yaml
gait: $examples/serpenoid_low_re_a6.5.json
trials: 1
measure_cycles: 1
identify: false
grade: false
YAML
lcm-logger -q "$dir/session.lcm" &
logger=$!
"$swimbench" plant --can udp:127.0.0.1:29301@29300 --config "$examples/plant.yaml" --seconds 12 2> "$dir/plant.err" &
"$swimbench" actuate --can udp:127.0.0.1:29300@29301 --config "$examples/actuate.yaml" --seconds 12 2> "$dir/actuate.err" &
sleep 0.8
"$swimbench" plan "$examples/serpenoid_low_re_a6.5.json" --period 1.0 --cycles 8 --id 1 > /dev/null
sleep 0.5
set +e
"$swimbench" run "$dir/exp.yaml" --out "$dir/exp" --nodes sim > "$dir/run.out" 2>&1
set -e
sleep 0.3
kill -INT "$logger"; wait "$logger" || true
reason=$(sqlite3 "$dir/exp/trials.sqlite" "SELECT valid || '|' || reason FROM trials WHERE trial = 0")
echo "trial: $reason"
case "$reason" in
  "0|another commander holds the robot (swimbench plan "*"); the trial did not start") ;;
  *) echo "FAIL: the trial ran beside the plan's commander"; cat "$dir/run.out"; exit 1;;
esac
python3 "$decoder" --types "$types" "$dir/session.lcm" > "$dir/events.jsonl"
python3 - "$dir/events.jsonl" <<'PY'
import json, sys
st = [{**e["fields"], **e["names"]} for e in map(json.loads, open(sys.argv[1])) if e["channel"] == "ACTUATOR_STATUS"]
refused = max((s["commands_refused_other_source"] for s in st), default=0)
commanders = sorted({s["commander"] for s in st})
print("commanders seen:", commanders, "refused:", refused)
if refused < 1: sys.exit("FAIL: nothing refused")
if not any(c.startswith("swimbench plan ") for c in commanders): sys.exit("FAIL: the plan was not the commander")
if any(c.startswith("swimbench run ") for c in commanders): sys.exit("FAIL: the run took the node over")
if any(s["client_state"] == "ESTOPPED" for s in st): sys.exit("FAIL: the refused trial e-stopped the robot")
print("PASS")
PY
