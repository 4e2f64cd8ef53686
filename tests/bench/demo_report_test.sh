#!/usr/bin/env bash
# The main job end to end, small: `swimbench demo` (model optimum, closed loop on the mismatched
# simulated plant, report) with a budget of 7 trials (open loop, one identification
# trial per actuator, then the plan on the identified response) must beat the open-loop model optimum by
# 15 %, write the summary the issue names, and a report that a real browser (Debian's headless
# Chromium) renders with every figure. Usage: demo_report_test.sh SWIMBENCH
set -euo pipefail
swimbench=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir" || true' EXIT
"$swimbench" demo --out "$dir/demo" --trials 7 > "$dir/demo.out" 2> "$dir/demo.err" || {
  echo "FAIL: demo exited with $?"; cat "$dir/demo.out" "$dir/demo.err"; exit 1; }
cat "$dir/demo.out"
grep -q "trial 7 of 7" "$dir/demo.err" || { echo "FAIL: no progress line for trial 7"; exit 1; }
grep -q "^| best / open loop |" "$dir/demo.out" || { echo "FAIL: no summary table"; exit 1; }
python3 - "$dir/demo/summary.json" <<'PY'
import json, os, sys
s = json.load(open(sys.argv[1]))
for k in ("open_loop_efficiency", "best_efficiency", "trials", "valid_trials", "best_gait",
          "plant_optimum_efficiency"):
    if k not in s or s[k] is None: sys.exit("FAIL: summary lacks %s" % k)
if s["trials"] != 7: sys.exit("FAIL: %d trials, asked for 7" % s["trials"])
g = json.load(open(s["best_gait"]))
if g.get("format") != "swimbench.gait/1": sys.exit("FAIL: best_gait is not a gait file")
ratio = s["best_efficiency"] / s["open_loop_efficiency"]
if ratio < 1.15: sys.exit("FAIL: best / open loop = %.3f < 1.15" % ratio)
print("best / open loop %.3f, best / plant optimum %.3f" % (ratio, s["best_efficiency"] / s["plant_optimum_efficiency"]))
PY
html="$dir/demo/report.html"
[ -f "$html" ] || { echo "FAIL: no report"; exit 1; }
n=$(grep -o 'src="data:image/png;base64,' "$html" | wc -l)
[ "$n" -eq 4 ] || { echo "FAIL: $n embedded figures, expected 4"; exit 1; }
rows=$(grep -c '^<tr[^>]*><td>[0-9]' "$html")
[ "$rows" -eq 8 ] || { echo "FAIL: $rows trial rows, expected 8 (7 and the plant optimum)"; exit 1; }
"$swimbench" report "$dir/demo" --screenshot "$dir/page.png" > "$dir/report.out"
info=$(file "$dir/page.png")
echo "$info"
case "$info" in *"PNG image data, 1200 x 3400"*) ;; *) echo "FAIL: not a 1200 x 3400 PNG"; exit 1;; esac
# A page that failed to render is a few kilobytes of white; the figures make it hundreds.
size=$(stat -c %s "$dir/page.png")
[ "$size" -gt 100000 ] || { echo "FAIL: screenshot only $size bytes"; exit 1; }
set +e
"$swimbench" report "$dir/nothing-here" > /dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "FAIL: report of a missing experiment exited $rc, expected 2"; exit 1; }

# An archived experiment: a copy under a path with spaces, quotes and a '#', mounted read-only in
# a mount namespace of its own. `report` refuses to write into it (2, and says --out), reports it
# elsewhere with --out (screenshot included, the path passed to Chromium as it is) and leaves the
# store byte for byte as it was.
archive="$dir/archive 'of' \"runs\" #1"
mkdir -p "$archive"
cp -r "$dir/demo" "$archive/exp"
rm -rf "$archive/exp/figures" "$archive/exp/report.html"
before=$(md5sum < "$archive/exp/trials.sqlite")
unshare -m bash -s "$swimbench" "$archive" <<'SH' || { echo "FAIL: the read-only archive"; exit 1; }
set -euo pipefail
swimbench=$1 archive=$2
mount --bind "$archive/exp" "$archive/exp"
mount -o remount,ro,bind "$archive/exp"
set +e
"$swimbench" report "$archive/exp" > /dev/null 2> "$archive/refused.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "report into a read-only experiment exited $rc, expected 2"; exit 1; }
grep -q -- "--out" "$archive/refused.err" || { echo "no hint at --out:"; cat "$archive/refused.err"; exit 1; }
"$swimbench" report "$archive/exp" --out "$archive/page 'x'" --screenshot "$archive/page 'x'/shot \"1\".png"
[ -s "$archive/page 'x'/report.html" ] && [ -s "$archive/page 'x'/shot \"1\".png" ]
SH
[ "$(md5sum < "$archive/exp/trials.sqlite")" = "$before" ] || { echo "FAIL: the store changed"; exit 1; }
n=$(grep -o 'src="data:image/png;base64,' "$archive/page 'x'/report.html" | wc -l)
[ "$n" -eq 4 ] || { echo "FAIL: $n embedded figures in the archive's report, expected 4"; exit 1; }
echo "read-only archive reported elsewhere, its store unchanged"
echo PASS
