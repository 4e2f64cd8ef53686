#!/usr/bin/env bash
# The tracking node on the plant's camera, a reset, and a session replayed, in a private network
# namespace. plant (camera with lens distortion and keystone) + actuate + a serpenoid plan;
# `track lcm:CAMERA --publish BODY_STATE` follows it live; a PLANT_RESET puts the robot back at
# the tank's centre mid-run; lcm-logger records it all. Checks:
# - BODY_STATE for nearly every CAMERA frame, stamped with the frame's time, its centre within
#   1 % of the body length of PLANT_TRUTH's backbone centre (the same definition: the mean of the
#   backbone over s), through the plant's distorted camera;
# - the reset: the truth's centre jumps to the tank centre and the tracker follows;
# - `swimbench replay` of the log to a second live tracker and `track lcm-log:` offline give
#   the same lines as the live tracker for the same frames (the frames arrive byte for byte).
# Usage: track_node_test.sh SWIMBENCH PLANT_YAML ACTUATE_YAML GAIT_FILE PYTHON_TYPES DECODER
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 plant_yaml=$2 actuate_yaml=$3 gait=$4 types=$5 decoder=$6
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
# The example plant has a real lens (barrel distortion, a slight tilt); the test needs one.
grep -q '^  distortion: \[-' "$plant_yaml" && grep -q '^  keystone: 0\.[0-9]*[1-9]' "$plant_yaml"
lcm-logger -q "$dir/session.lcm" &
logger=$!
sleep 0.3
"$swimbench" plant --can udp:127.0.0.1:29201@29200 --config "$plant_yaml" --seconds 30 \
  --write-calibration "$dir/calib.yaml" 2> "$dir/plant.err" &
plant=$!
sleep 0.3
"$swimbench" track lcm:CAMERA --calib "$dir/calib.yaml" --publish BODY_STATE \
  --out "$dir/live.jsonl" 2> "$dir/track.err" &
track=$!
"$swimbench" actuate --can udp:127.0.0.1:29200@29201 --config "$actuate_yaml" 2> "$dir/actuate.err" &
actuate=$!
sleep 0.5
"$swimbench" plan "$gait" --period 1.0 --id 7 > /dev/null
sleep 2.5
python3 - "$types" <<'PY'
import socket, struct, sys, time
sys.path.insert(0, sys.argv[1])
from swimbench_lcm.plant_reset_t import plant_reset_t
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
m = plant_reset_t()  # outside the tank: refused, counted
m.utime, m.to_centre, m.pose = int(time.time() * 1e6), False, [5.0, 0.0, 0.0]
s.sendto(struct.pack(">II", 0x4c433032, 0) + b"PLANT_RESET\0" + m.encode(), ("239.255.76.67", 7667))
PY
reset_at=$(date +%s%6N)
"$swimbench" plant-reset
reset_done=$(date +%s%6N)
sleep 1.2
kill -INT "$plant"; wait "$plant"
kill -INT "$actuate" "$track"; wait "$actuate" "$track" || true
sleep 0.2
kill -INT "$logger"; wait "$logger" || true
cat "$dir/plant.err" "$dir/track.err"

# The same session again: replayed to a live tracker, and re-tracked offline from the log.
"$swimbench" track lcm:CAMERA --calib "$dir/calib.yaml" --out "$dir/replayed.jsonl" 2> "$dir/track2.err" &
track=$!
sleep 0.3
"$swimbench" replay "$dir/session.lcm" --channel CAMERA --speed 1
sleep 0.3
kill -INT "$track"; wait "$track" || true
cat "$dir/track2.err"
"$swimbench" track "lcm-log:$dir/session.lcm" --calib "$dir/calib.yaml" --out "$dir/offline.jsonl"

python3 "$decoder" --types "$types" "$dir/session.lcm" > "$dir/events.jsonl"
python3 - "$dir" "$reset_at" "$reset_done" <<'PY'
import json, math, sys
d, reset_at, reset_done = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
ev = [json.loads(l) for l in open(d + "/events.jsonl")]
all_cam = [e["fields"] for e in ev if e["channel"] == "CAMERA"]
truth = {e["fields"]["utime"]: e["fields"] for e in ev if e["channel"] == "PLANT_TRUTH"}
body = [e["fields"] for e in ev if e["channel"] == "BODY_STATE"]
status = [e["fields"] for e in ev if e["channel"] == "NODE_STATUS" and e["fields"]["node"] == "track"]
fail = []
# The live tracker starts after the plant: count the frames from its first result on.
cam = [c for c in all_cam if body and c["utime"] >= body[0]["utime"]]
L = 0.3
# A tracker that falls behind keeps the newest frames and says how many it skipped; a sanitizer
# build tracks at about 40 frames/s, so only half the frames are required here.
print("BODY_STATE for %d of %d CAMERA frames" % (len(body), len(cam)))
if len(body) < 0.5 * len(cam):
    fail.append("BODY_STATE for %d of %d CAMERA frames" % (len(body), len(cam)))
valid = [b for b in body if b["valid"]]
if len(valid) < 0.95 * len(body):
    fail.append("only %d of %d BODY_STATE valid: %s" % (len(valid), len(body), sorted({b["reason"] for b in body if not b["valid"]})))
errs = []
for b in valid:
    t = truth.get(b["utime"])
    if t is None:
        fail.append("BODY_STATE utime %d matches no PLANT_TRUTH" % b["utime"]); break
    cx = sum(t["backbone_x"]) / len(t["backbone_x"]); cy = sum(t["backbone_y"]) / len(t["backbone_y"])
    errs.append(math.hypot(b["centroid"][0] - cx, b["centroid"][1] - cy) / L)
errs.sort()
if errs:
    print("tracked centre against the truth, of L: median %.3f %%, p99 %.3f %%, max %.3f %% over %d frames"
          % (100 * errs[len(errs) // 2], 100 * errs[int(0.99 * (len(errs) - 1))], 100 * errs[-1], len(errs)))
    if errs[len(errs) // 2] > 0.005 or errs[int(0.99 * (len(errs) - 1))] > 0.01:
        fail.append("tracked centre too far from the truth")
# The reset: before it the robot had swum away from where it started; just after, the truth's
# pose is the tank centre (x, y = 0), and so is the tracked centre within a body length.
before = max(u for u in truth if u <= reset_at)
after = sorted((u, t) for u, t in truth.items() if u >= before)
jump = next(((u, t) for (u, t), (u0, t0) in zip(after[1:], after) if math.hypot(t["pose"][0] - t0["pose"][0], t["pose"][1] - t0["pose"][1]) > 0.05), None)
if math.hypot(*truth[before]["pose"][:2]) < 0.05: fail.append("the robot was already at the centre: the reset test proves nothing")
if jump is None:
    fail.append("PLANT_RESET: the truth never jumped")
else:
    u, t = jump
    print("reset seen in the truth %.1f ms after `swimbench plant-reset` returned (truth at 60 Hz); pose then (%.3f, %.3f)" % ((u - reset_done) / 1000, t["pose"][0], t["pose"][1]))
    if math.hypot(t["pose"][0], t["pose"][1]) > 0.02: fail.append("reset did not go to the centre")
    if u - reset_done > 100000: fail.append("reset took effect only %.0f ms after it was sent" % ((u - reset_done) / 1000))
    later = [b for b in valid if b["utime"] > u + 100000]
    if not later or math.hypot(*later[0]["centroid"]) > L: fail.append("tracker did not follow the reset")
plant_status = [e["fields"] for e in ev if e["channel"] == "NODE_STATUS" and e["fields"]["node"] == "plant"]
if not plant_status or "resets 1, refused 1" not in plant_status[-1]["detail"]:
    fail.append("the out-of-tank reset was not refused and counted: %s" % (plant_status[-1]["detail"] if plant_status else "no plant status"))
if not status or status[-1]["messages_in"] < len(body) - 70:
    fail.append("track NODE_STATUS missing or not counting")
if not status or not 4 << 20 < status[-1]["resident_bytes"] < 2 << 30:
    fail.append("track NODE_STATUS resident memory %r" % (status[-1]["resident_bytes"] if status else None))
def lines(p):
    # "t" counts from each tracker's first frame, so it is left out of the comparison.
    out = {}
    for l in open(p):
        j = json.loads(l); j.pop("t"); out[j["frame"]] = j
    return out
live, replayed, offline = lines(d + "/live.jsonl"), lines(d + "/replayed.jsonl"), lines(d + "/offline.jsonl")
common = set(live) & set(replayed)
if len(replayed) < 0.5 * len(all_cam): fail.append("replayed tracker saw %d of %d frames" % (len(replayed), len(cam)))
if len(offline) != len(all_cam): fail.append("offline re-track: %d lines for %d frames" % (len(offline), len(all_cam)))
differ = [f for f in common if live[f] != replayed[f] or live[f] != offline[f]]
print("live, replayed and offline tracking: %d frames in common, %d differ" % (len(common), len(differ)))
if differ: fail.append("frames %s tracked differently after the replay" % sorted(differ)[:5])
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
