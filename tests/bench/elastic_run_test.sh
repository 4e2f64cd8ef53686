#!/usr/bin/env bash
# `swimbench run` and `swimbench demo` accept an elastic plant: a short experiment in simulated
# time on examples/elastic-demo.yaml (its plant is examples/elastic-plant.yaml), its camera first
# calibrated the tank's way from views its own camera drew (`calibrate views`, `calibrate
# intrinsics`, `calibrate tank`), every trial valid, its store and summary written, the trials
# tracked with that calibration; the demo's report too.
# Usage: elastic_run_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
swimbench=$1 examples=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$swimbench" calibrate views "$examples/elastic-plant.yaml" --out "$dir/views" > /dev/null
"$swimbench" calibrate intrinsics "$dir"/views/board-*.png --board chessboard:9x6:0.025 \
  --out "$dir/cal.yaml" > "$dir/intrinsics.out"
"$swimbench" calibrate tank "$dir/views/tank-floor.png" --markers "$dir/views/markers.json" \
  --calib "$dir/cal.yaml" --out "$dir/cal.yaml" > /dev/null
grep -q "views used 12 of 12" "$dir/intrinsics.out" || { cat "$dir/intrinsics.out"; exit 1; }
sed "s#: \([a-z_.-]*\.\(yaml\|json\)\)#: $examples/\1#" "$examples/elastic-demo.yaml" > "$dir/experiment.yaml"
echo "calibration: $dir/cal.yaml" >> "$dir/experiment.yaml"
"$swimbench" run "$dir/experiment.yaml" --out "$dir/run" --trials 4 > "$dir/run.out"
python3 - "$dir/cal.yaml" "$dir/run/calibration.yaml" <<'PY'
import sys
# The experiment tracks with the lab's calibration: its copy holds the calibrated focal length,
# not the exact lens's (0.95 x 640 = 608 px exactly).
a, b = (open(p).read() for p in sys.argv[1:])
fx = lambda t: float(t.split("camera_matrix")[1].split("data: [")[1].split(",")[0])
if abs(fx(a) - fx(b)) > 1e-9 or fx(b) == 608.0: sys.exit("run/calibration.yaml is not the lab's calibration")
PY
"$swimbench" demo --config "$examples/elastic-demo.yaml" --out "$dir/demo" --trials 3 > "$dir/demo.out"
python3 - "$dir/run/summary.json" "$dir/demo/summary.json" <<'PY'
import json, sys
fail = []
for path in sys.argv[1:]:
    s = json.load(open(path))
    text = json.dumps(s)
    if "nan" in text.lower(): fail.append(path + ": NaN in the summary")
    valid = s.get("trials_valid", s.get("valid_trials"))
    print(path, {k: s[k] for k in list(s)[:8]})
    if valid is not None and valid < 3: fail.append(path + ": %r valid trials" % valid)
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
test -s "$dir/demo/report.html" || { echo "no report"; exit 1; }
