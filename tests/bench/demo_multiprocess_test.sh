#!/usr/bin/env bash
# `swimbench demo --multiprocess`, small: the plant, actuate and track nodes as separate processes
# (the demo moves itself into a private network namespace as root), every trial over LCM and the
# UDP CAN transport in real time. The closed loop must beat the open-loop model optimum by 10 %
# in 7 trials (the open loop, one identification trial per actuator, the plan on the identified
# response, one measured step; a smoke test, so less than the deterministic in-process demo's
# 15 %), and each trial's measured displacement per cycle (camera, tracker, BODY_STATE) must
# agree with the plant's own (PLANT_TRUTH) within 2 %. Every trial's outcome goes out on
# TRIAL_RESULT as it ends, with the numbers the store keeps, and where it stands on
# TRIAL_PROGRESS while it runs.
# Usage: demo_multiprocess_test.sh SWIMBENCH LCM_PYTHON_TYPES DECODE_LCM_LOG
set -euo pipefail
swimbench=$1 types=$2 decode=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir" || true' EXIT
if ! "$swimbench" demo --multiprocess --out "$dir/demo" --trials 7 > "$dir/out" 2> "$dir/err"; then
  echo "FAIL: demo --multiprocess failed"; cat "$dir/out" "$dir/err"; tail -n 5 "$dir"/demo/nodes/*.log; exit 1
fi
cat "$dir/out"; grep -v "^trial" "$dir/err" || true
for n in plant actuate track; do
  [ -s "$dir/demo/nodes/$n.log" ] || { echo "FAIL: no log of the $n node"; exit 1; }
done
[ -s "$dir/demo/session.lcm" ] || { echo "FAIL: no LCM log of the session"; exit 1; }
[ -s "$dir/demo/calibration.yaml" ] || { echo "FAIL: no calibration in the experiment"; exit 1; }
python3 - "$dir/demo" <<'PY'
import json, sqlite3, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
ratio = s["best_efficiency"] / s["open_loop_efficiency"]
print("best / open loop %.3f over %d trials (%d valid)" % (ratio, s["trials"], s["valid_trials"]))
if s["trials"] != 7 or s["valid_trials"] < 6: sys.exit("FAIL: too few valid trials")
if ratio < 1.10: sys.exit("FAIL: best / open loop %.3f < 1.10" % ratio)
rows = sqlite3.connect(d + "/trials.sqlite").execute(
    "SELECT trial, displacement, truth_displacement FROM trials WHERE valid = 1").fetchall()
checked = 0
for trial, measured, truth in rows:
    if abs(truth) < 0.02: continue
    err = abs(measured - truth) / abs(truth)
    print("trial %d: measured %.4f, truth %.4f L per cycle (%.2f %%)" % (trial + 1, measured, truth, 100 * err))
    if err > 0.02: sys.exit("FAIL: trial %d measured off the truth by %.2f %%" % (trial + 1, 100 * err))
    checked += 1
if checked < 3: sys.exit("FAIL: only %d trials compared with the truth" % checked)
PY
python3 "$decode" --types "$types" "$dir/demo/session.lcm" --channel TRIAL_RESULT > "$dir/results.jsonl"
python3 - "$dir/demo" "$dir/results.jsonl" <<'PY'
import json, math, sqlite3, sys
d, results = sys.argv[1:]
sent = [json.loads(l)["fields"] for l in open(results) if l.strip()]
stored = sqlite3.connect(d + "/trials.sqlite").execute(
    "SELECT trial, kind, valid, efficiency FROM trials ORDER BY trial").fetchall()
if len(sent) != len(stored): sys.exit("FAIL: %d TRIAL_RESULT messages for %d trials" % (len(sent), len(stored)))
for m, (trial, kind, valid, eff) in zip(sent, stored):
    if m["trial"] != trial + 1 or m["budget"] != 7 or m["kind"] != kind or bool(m["valid"]) != bool(valid):
        sys.exit("FAIL: TRIAL_RESULT %s does not match trial %d (%s, valid %d)" % (m, trial + 1, kind, valid))
    if valid and not math.isclose(m["efficiency"], eff, rel_tol=1e-9):
        sys.exit("FAIL: trial %d sent efficiency %r, stored %r" % (trial + 1, m["efficiency"], eff))
print("TRIAL_RESULT: %d messages, one per trial, as stored" % len(sent))
PY
# TRIAL_PROGRESS while each trial runs: its number, kind and phases in order, the measured cycles
# counted up, and with every cycle measured the displacement the trial then stored.
python3 "$decode" --types "$types" "$dir/demo/session.lcm" --channel TRIAL_PROGRESS > "$dir/progress.jsonl"
python3 - "$dir/demo" "$dir/progress.jsonl" <<'PY'
import json, math, sqlite3, sys
d, path = sys.argv[1:]
sent = [json.loads(l)["fields"] for l in open(path) if l.strip()]
stored = sqlite3.connect(d + "/trials.sqlite").execute(
    "SELECT trial, kind, valid, displacement FROM trials ORDER BY trial").fetchall()
for trial, kind, valid, displacement in stored:
    mine = [m for m in sent if m["trial"] == trial + 1]
    if len(mine) < 10: sys.exit("FAIL: trial %d: %d TRIAL_PROGRESS messages" % (trial + 1, len(mine)))
    if any(m["kind"] != kind or m["budget"] != 7 for m in mine): sys.exit("FAIL: trial %d: kind or budget wrong" % (trial + 1))
    phases = [m["phase"] for m in mine]  # the type's constants RAMP_IN 0 .. RAMP_OUT 3
    counts = [m["measured_cycles"] for m in mine]
    if phases != sorted(phases) or counts != sorted(counts): sys.exit("FAIL: trial %d: phases %s, cycles %s out of order" % (trial + 1, phases, counts))
    if not valid: continue
    if set(phases) != {0, 1, 2, 3} or counts[-1] != 3: sys.exit("FAIL: trial %d: phases %s, cycles %s" % (trial + 1, sorted(set(phases)), counts[-1]))
    final = [m for m in mine if m["measured_cycles"] == 3][0]
    if not math.isclose(final["displacement"], displacement, rel_tol=0.01):
        sys.exit("FAIL: trial %d: %r so far after 3 cycles, %r stored" % (trial + 1, final["displacement"], displacement))
print("TRIAL_PROGRESS: %d messages; every valid trial's measured-so-far displacement as stored within 1 %%" % len(sent))
PY
echo PASS
