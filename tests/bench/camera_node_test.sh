#!/usr/bin/env bash
# The camera node on LCM, in a private network namespace, fed with rendered frames whose truth
# is known (a folder of images, paced at 30 fps as a camera would be): raw frames recorded by
# lcm-logger and tracked offline; JPEG frames tracked live by the track node. The JPEG session
# must be much smaller and tracked as well as the raw one (curvature error against the truth);
# the node reports itself in NODE_STATUS; sources it cannot open are refused with status 2.
# The V4L2 path (a real driver's time stamps) is tested under qemu in tests/vision/v4l2/.
# Usage: camera_node_test.sh SWIMBENCH LCM_TYPES_DIR DECODE_PY
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 types=$2 decode=$3
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
fail=0
"$swimbench" render --out "$dir/r" --frames 60 --fps 30 > /dev/null
calib=(--calib "$dir/r/calibration.yaml" --background "$dir/r/background.png")

lcm-logger -q "$dir/raw.lcm" &
logger=$!
sleep 0.3
"$swimbench" camera "$dir/r/frames" --folder-fps 30 2> "$dir/raw.err" ||
  { echo "FAIL: the camera node (raw) failed"; cat "$dir/raw.err"; fail=1; }
sleep 0.3
kill "$logger"; wait "$logger" || true
"$swimbench" track "lcm-log:$dir/raw.lcm" "${calib[@]}" --out "$dir/raw.jsonl" 2> /dev/null

lcm-logger -q "$dir/jpeg.lcm" &
logger=$!
"$swimbench" track lcm:CAMERA "${calib[@]}" --max-frames 60 --out "$dir/live.jsonl" \
  2> "$dir/track.err" &
track=$!
sleep 1
"$swimbench" camera "$dir/r/frames" --folder-fps 30 --jpeg 85 2> "$dir/jpeg.err" ||
  { echo "FAIL: the camera node (JPEG) failed"; cat "$dir/jpeg.err"; fail=1; }
sleep 1
kill -TERM "$track" 2> /dev/null || true
wait "$track" || true
kill "$logger"; wait "$logger" || true
cat "$dir/raw.err" "$dir/jpeg.err" "$dir/track.err"
grep -q "60 frames published, 0 dropped" "$dir/jpeg.err" || { echo "FAIL: not 60 frames published"; fail=1; }
python3 "$decode" --types "$types" --channel NODE_STATUS "$dir/jpeg.lcm" | grep '"node": "camera"' |
  tail -1 > "$dir/status.json"
grep -q '"state": "ended".*60 frames published' "$dir/status.json" ||
  { echo "FAIL: no final NODE_STATUS from the camera node"; cat "$dir/status.json"; fail=1; }

python3 - "$dir/r/truth.jsonl" "$dir/raw.jsonl" "$dir/live.jsonl" "$dir/raw.lcm" "$dir/jpeg.lcm" <<'PY' || fail=1
import json, math, os, sys
def load(p):
    return {d["frame"]: d for d in map(json.loads, open(p))}
truth, raw, live = load(sys.argv[1]), load(sys.argv[2]), load(sys.argv[3])
def curvature_error(run):  # mean over valid frames of the RMS error relative to the truth's RMS
    e = []
    for f, d in run.items():
        if not d["valid"]:
            continue
        k, kt = d["curvature"], truth[f]["curvature"]
        n = min(len(k), len(kt))
        rms = math.sqrt(sum(x * x for x in kt) / len(kt))
        e.append(math.sqrt(sum((k[i] - kt[i]) ** 2 for i in range(n)) / n) / rms)
    return sum(e) / max(len(e), 1), len(e)
(raw_err, raw_valid), (live_err, live_valid) = curvature_error(raw), curvature_error(live)
ratio = os.path.getsize(sys.argv[5]) / os.path.getsize(sys.argv[4])
print(f"raw: {raw_valid} of {len(raw)} valid, curvature error {raw_err:.3f}; JPEG live: "
      f"{live_valid} of {len(live)} valid, {live_err:.3f}; JPEG session {ratio:.2f} of raw")
ok = raw_valid == 60 and live_valid == 60 and ratio < 0.25
ok = ok and live_err <= 1.1 * raw_err + 0.01 and raw_err < 0.3
print("PASS frames" if ok else "FAIL: the JPEG frames are not tracked as the raw ones")
sys.exit(0 if ok else 1)
PY

set +e
"$swimbench" camera "$dir/none" > /dev/null 2> "$dir/bad.err"; rc1=$?
"$swimbench" camera /dev/video63 > /dev/null 2>> "$dir/bad.err"; rc2=$?
"$swimbench" camera "$dir/r/frames" --jpeg 101 > /dev/null 2>> "$dir/bad.err"; rc3=$?
set -e
cat "$dir/bad.err"
[ "$rc1$rc2$rc3" = 222 ] || { echo "FAIL: bad sources gave $rc1 $rc2 $rc3, expected 2 2 2"; fail=1; }
[ "$fail" -eq 0 ] && echo PASS
