#!/usr/bin/env bash
# The simulated set end to end, in a private network namespace (run as root): `swimbench launch`
# starts the plant, the actuate node (UDP CAN + LCM) and the tracker on the plant's camera, a
# gait file goes out as a GAIT_PLAN,
# lcm-logger records the session, and the decoded log is summarised: how far the simulated robot
# swam under the plan, how well the tracker followed it, what the actuate node reported, and that
# the controller vented when the nodes were stopped.
#   scripts/sim-demo.sh [BUILD_DIR=build/release] [GAIT=examples/serpenoid_low_re_a6.5.json]
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
cd "$(dirname "$0")/.."
build=${1:-build/release}
gait=${2:-examples/serpenoid_low_re_a6.5.json}
source scripts/lcm-netns.sh
lcm-logger -q "$dir/session.lcm" &
logger=$!
sleep 0.3
"$build/swimbench" launch examples/sim.launch.yaml --seconds 8 > "$dir/launch.log" &
launch=$!
sleep 1
"$build/swimbench" plan "$gait" --period 1.0 --cycles 5
wait "$launch"
sleep 0.3
kill -INT "$logger"; wait "$logger" || true
grep -E "^\[launch\]" "$dir/launch.log" || true
python3 scripts/decode_lcm_log.py --types "$build/lcmtypes/python" "$dir/session.lcm" > "$dir/events.jsonl"
python3 - "$dir/events.jsonl" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
truth = [{**e["fields"], **e["names"]} for e in ev if e["channel"] == "PLANT_TRUTH"]
status = [{**e["fields"], **e["names"]} for e in ev if e["channel"] == "ACTUATOR_STATUS"]
cams = sum(1 for e in ev if e["channel"] == "CAMERA")
swim = [t for t in truth if t["controller_state"] == "OPERATIONAL"]
print("messages: %d camera frames, %d truth, %d actuator status" % (cams, len(truth), len(status)))
if swim:
    a, b = swim[0], swim[-1]
    d = math.hypot(b["pose"][0] - a["pose"][0], b["pose"][1] - a["pose"][1])
    print("while the controller was operational: swam %.3f m in %.1f s (heading %.2f -> %.2f rad)" % (d, (b["utime"] - a["utime"]) / 1e6, a["pose"][2], b["pose"][2]))
body = [e["fields"] for e in ev if e["channel"] == "BODY_STATE"]
by_time = {t["utime"]: t for t in truth}
err = sorted(math.hypot(b["centroid"][0] - sum(by_time[b["utime"]]["backbone_x"]) / len(by_time[b["utime"]]["backbone_x"]),
                        b["centroid"][1] - sum(by_time[b["utime"]]["backbone_y"]) / len(by_time[b["utime"]]["backbone_y"]))
             for b in body if b["valid"] and b["utime"] in by_time)
if err:
    print("tracker: %d BODY_STATE (%d valid); centre against the truth: median %.2f mm, max %.2f mm"
          % (len(body), sum(b["valid"] for b in body), 1000 * err[len(err) // 2], 1000 * err[-1]))
else:
    print("tracker: no valid BODY_STATE")
if status:
    s = status[-1]
    print("actuate: %s, clamps %d magnitude / %d slew, %d refused messages" % (s["client_state"], s["magnitude_clamps"], s["slew_clamps"], s["commands_rejected"]))
if truth:
    print("controller at the end: %s (%s)" % (truth[-1]["controller_state"], truth[-1]["vent_reason"]))
PY
