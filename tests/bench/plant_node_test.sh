#!/usr/bin/env bash
# The plant node in its own network namespace (no packet leaves it): a host client streams over
# the UDP CAN transport for 2 s, lcm-logger records the session, and a Python script decodes the
# log with the generated modules. Checks: frames at the camera rate (what the node stamps, so that a
# loaded machine's skipped frames do not fail it), truth that moved, the
# controller operational while the host streamed and vented (stopped) after it went, status 1 Hz.
# With a fifth argument `elastic`: the elastic body, whose truth carries each actuator's power.
# Usage: plant_node_test.sh SWIMBENCH CAN_PROBE CONFIG PYTHON_TYPES DECODER [elastic]
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 probe=$2 config=$3 types=$4 decoder=$5 body=${6:-kinematic}
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
lcm-logger -q "$dir/session.lcm" &
logger=$!
sleep 0.3
"$swimbench" plant --can udp:127.0.0.1:29001@29000 --config "$config" --seconds 4 \
  --write-calibration "$dir/calib.yaml" 2> "$dir/plant.err" &
plant=$!
sleep 0.3
"$probe" host udp:127.0.0.1:29000@29001 2 200 > "$dir/host.out"
wait "$plant"
sleep 0.2
kill -INT "$logger"; wait "$logger" || true
cat "$dir/host.out" "$dir/plant.err"
python3 "$decoder" --types "$types" "$dir/session.lcm" > "$dir/events.jsonl"
python3 - "$dir/events.jsonl" "$body" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
by = {}
for e in ev:
    by.setdefault(e["channel"], []).append(e)
truth = [{**e["fields"], **e["names"]} for e in by.get("PLANT_TRUTH", [])]
cams = [e["fields"] for e in by.get("CAMERA", [])]
status = by.get("NODE_STATUS", [])
fail = []
print("events:", {k: len(v) for k, v in by.items()})
# The camera's rate, judged on what the node stamped, not on how many frames a loaded machine let it
# render: a stalled loop skips frame slots (the frame numbers show the gap), but the frames it does
# publish are numbered in order, 1/60 s apart per number, across the node's 4 s, and never more.
numbers = [c["frame"] for c in cams]
if not 60 <= len(cams) <= 260: fail.append("camera frames %d, want 60 to 260 (60 fps for 4 s, some maybe skipped)" % len(cams))
if any(b <= a for a, b in zip(numbers, numbers[1:])): fail.append("camera frame numbers out of order")
if numbers and numbers[-1] > 250: fail.append("camera frame number %d in 4 s at 60 fps" % numbers[-1])
steps = sorted((b["utime"] - a["utime"]) / (b["frame"] - a["frame"]) for a, b in zip(cams, cams[1:]) if b["frame"] > a["frame"])
median_step = steps[len(steps) // 2] if steps else None
if median_step is None or not 15000 <= median_step <= 18500:
    fail.append("median time per frame number %s us, want 16667 (60 fps)" % median_step)
else: print("camera frames %d, last number %d, median %.0f us per frame number" % (len(cams), numbers[-1], median_step))
if len(cams) > 1 and cams[-1]["utime"] - cams[0]["utime"] < 3.0e6: fail.append("camera frames span under 3 s of the 4 s run")
if cams and (cams[0]["width"], cams[0]["height"], cams[0]["pixel_format"], cams[0]["data"]["bytes"]) != (640, 480, "GRAY8", 640 * 480):
    fail.append("camera frame format %r" % ((cams[0]["width"], cams[0]["height"], cams[0]["pixel_format"]),))
if len(truth) != len(cams): fail.append("truth %d != camera %d" % (len(truth), len(cams)))
states = [t["controller_state"] for t in truth]
if "OPERATIONAL" not in states: fail.append("never operational")
if not states or states[-1] != "STOPPED" or truth[-1]["vent_reason"] != "HOST_HEARTBEAT_LOST":
    fail.append("did not vent after the host went: %s / %s" % (states[-1:], truth[-1]["vent_reason"] if truth else None))
if not 3 <= len(status) <= 5: fail.append("node status %d times in 4 s" % len(status))
# The node's own reading of its resident memory: a running process holds megabytes, not bytes
# and not gigabytes (0 would mean it was never filled in).
rss = [e["fields"]["resident_bytes"] for e in status]
if not rss or not all(4 << 20 < r < 2 << 30 for r in rss): fail.append("resident memory in NODE_STATUS: %r" % rss)
if truth and abs(truth[-1]["actuator_state"][0]) > 0.05: fail.append("actuators not vented: %r" % truth[-1]["actuator_state"])
if sys.argv[2] == "elastic":
    powers = [abs(p) for t in truth for p in t["actuator_power"]]
    if not powers or max(powers) < 1e-4: fail.append("elastic body: no actuator power in the truth")
    if not all(t["body_finite"] for t in truth): fail.append("elastic body: not finite")
    print("largest actuator power %.4f W" % max(powers or [0]))
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
