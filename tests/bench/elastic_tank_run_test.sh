#!/usr/bin/env bash
# The closed loop against the elastic robot seen through a real tank's artefacts
# (examples/elastic-tank-demo.yaml: caustics, uneven lighting, a sweeping glare, bubbles, a
# tether, a duller body, motion blur): every trial valid, none lost to tracking, and each trial's
# measured displacement within 3 % and a camera pixel (533 px/m) of the plant's truth.
# Usage: elastic_tank_run_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
swimbench=$1 examples=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# Without the grading search (hundreds of simulated trials): this is about the tracking.
sed -e "s#: \([a-z_.-]*\.\(yaml\|json\)\)#: $examples/\1#" -e "s#^grade: true#grade: false#" \
  "$examples/elastic-tank-demo.yaml" > "$dir/experiment.yaml"
"$swimbench" run "$dir/experiment.yaml" --out "$dir/run" --trials 5 > "$dir/run.out"
python3 - "$dir/run/trials.sqlite" <<'PY'
import sqlite3, sys
rows = sqlite3.connect(sys.argv[1]).execute(
    "select trial, kind, valid, reason, displacement, truth_displacement from trials").fetchall()
fail, compared = [], 0
for trial, kind, valid, reason, d, truth in rows:
    print(trial + 1, kind, "valid" if valid else "invalid: " + reason, d, truth)
    if not valid:
        fail.append("trial %d invalid: %s" % (trial + 1, reason))
    elif abs(truth) >= 0.02:
        compared += 1
        if abs(d - truth) > 0.03 * abs(truth) + 1 / 533:
            fail.append("trial %d measured %.4f m, truth %.4f m" % (trial + 1, d, truth))
if len(rows) != 5: fail.append("%d trials, 5 asked" % len(rows))
if compared < 2: fail.append("only %d trials moved enough to compare" % compared)
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
