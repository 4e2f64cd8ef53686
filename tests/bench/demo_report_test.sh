#!/usr/bin/env bash
# The main job end to end, small: `swimbench demo` (model optimum, closed loop on the mismatched
# simulated plant, report) with a budget of 7 trials (open loop, one identification
# trial per actuator, then the plan on the identified response) must beat the open-loop model optimum by
# 15 %, write the summary the issue names, and a report that a real browser (Debian's headless
# Chromium) renders with every figure, each an interactive chart (report_charts_check.py) with
# its numbers beside it. Usage: demo_report_test.sh SWIMBENCH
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
# The numbers behind every figure, beside it; the learning curve's against the store as read by
# sqlite3 (its best so far recomputed here), the scatter's likewise.
python3 - "$dir/demo" <<'PY'
import json, math, os, sqlite3, sys
d = sys.argv[1]
pngs = sorted(f for f in os.listdir(d + "/figures") if f.endswith(".png"))
if len(pngs) != 4: sys.exit("FAIL: %d figures" % len(pngs))
for f in pngs:
    if not os.path.exists(d + "/figures/" + f[:-4] + ".json"): sys.exit("FAIL: no data beside " + f)
    if ('href="figures/%s.json"' % f[:-4]) not in open(d + "/report.html").read(): sys.exit("FAIL: no link to %s's data" % f)
rows = sqlite3.connect(d + "/trials.sqlite").execute(
    "SELECT trial, kind, valid, efficiency, predicted FROM trials ORDER BY trial").fetchall()
curve = json.load(open(d + "/figures/learning_curve.json"))
if len(curve["trials"]) != len(rows): sys.exit("FAIL: learning curve has %d trials, store %d" % (len(curve["trials"]), len(rows)))
sign = 1 if all(t["efficiency_along_travel"] * (e or 0) >= 0 for t, (_, _, _, e, _) in zip(curve["trials"], rows)) else -1
best = -math.inf
for t, (i, kind, valid, eff, _) in zip(curve["trials"], rows):
    if (t["trial"], t["kind"], t["valid"]) != (i, kind, bool(valid)): sys.exit("FAIL: curve row %r, store %r" % (t, (i, kind, valid)))
    if abs(t["efficiency_along_travel"] - sign * eff) > 1e-12 * abs(eff): sys.exit("FAIL: trial %d efficiency" % i)
    if valid and kind != "plant-optimum":
        best = max(best, sign * eff)
        if abs(t["best_so_far"] - best) > 1e-12 * abs(best): sys.exit("FAIL: trial %d best so far %r, %r" % (i, t["best_so_far"], best))
scatter = json.load(open(d + "/figures/measured_vs_predicted.json"))["points"]
want = [(i, eff, p) for i, _, valid, eff, p in rows if valid and p is not None and math.isfinite(p)]
if [(p["trial"], p["measured"], p["predicted"]) for p in scatter] != want: sys.exit("FAIL: the scatter's points are not the store's")
print("figure data: 4 JSON files, the learning curve and the scatter match the store")
PY
# The interactive charts, drawn by a real browser: every chart's marks as its data calls for, and
# a quiet console.
python3 "$(dirname "$0")/report_charts_check.py" "$dir/demo/report.html" "$dir/demo/figures"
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
