#!/usr/bin/env bash
# One trial sequence, two adapters: the same open-loop trial of examples/demo.yaml run in one
# process (simulated time) and over LCM against the simulated nodes (`demo --multiprocess`, real
# time, UDP CAN) must measure the same displacement per cycle and efficiency within the camera's
# noise: each path's own measurement agrees with the plant's truth to about 2 % (demo tests), so
# the two may differ by 2 % in displacement and 3 % in efficiency; a time shift from the real-time
# command path changes neither. Usage: trial_paths_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
swimbench=$1 examples=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir" || true' EXIT
"$swimbench" run "$examples/demo.yaml" --out "$dir/inproc" --trials 1 > "$dir/inproc.out"
if ! "$swimbench" demo --multiprocess --out "$dir/lcm" --trials 1 > "$dir/lcm.out" 2> "$dir/lcm.err"; then
  echo "FAIL: demo --multiprocess failed"; cat "$dir/lcm.out" "$dir/lcm.err"; exit 1
fi
python3 - "$dir/inproc/trials.sqlite" "$dir/lcm/trials.sqlite" <<'PY'
import sqlite3, sys
q = "SELECT valid, reason, displacement, efficiency, truth_displacement FROM trials WHERE trial = 0"
a = sqlite3.connect(sys.argv[1]).execute(q).fetchone()
b = sqlite3.connect(sys.argv[2]).execute(q).fetchone()
print("in process: valid %d, displacement %.4f, efficiency %.4f, truth %.4f (%s)" % (a[0], a[2], a[3], a[4], a[1]))
print("over LCM:   valid %d, displacement %.4f, efficiency %.4f, truth %.4f (%s)" % (b[0], b[2], b[3], b[4], b[1]))
if not (a[0] and b[0]): sys.exit("FAIL: a trial was not valid")
dd = abs(a[2] - b[2]) / abs(a[2]); de = abs(a[3] - b[3]) / abs(a[3])
print("differ by %.2f %% (displacement), %.2f %% (efficiency)" % (100 * dd, 100 * de))
if dd > 0.02 or de > 0.03: sys.exit("FAIL: the two adapters disagree beyond the camera's noise")
print("PASS")
PY
