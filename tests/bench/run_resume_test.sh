#!/usr/bin/env bash
# `swimbench run` killed with SIGKILL at random moments and resumed with --resume, until it
# finishes: its trial store must equal, trial for trial, that of a run never interrupted (the
# trials, the identification, the re-optimisation and the search are deterministic), so no
# trial was repeated, lost or half-recorded, whichever stage (open loop, identification,
# re-optimised, measured steps) a kill interrupted.
# Usage: run_resume_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
swimbench=$1 examples=$2
dir=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT
cat > "$dir/refine.yaml" <<YAML
plant: $examples/mismatch-plant.yaml
actuate: $examples/mismatch-actuate.yaml
gait: $examples/two_mode_low_re.json
period_s: 1.0
trials: 8
measure_cycles: 2
identify: true
grade: false
YAML
"$swimbench" run "$dir/refine.yaml" --out "$dir/reference" > "$dir/reference.out" 2>&1
RANDOM=7
kills=0
count() {
  if [ -f "$dir/killed/trials.sqlite" ]; then
    sqlite3 "file:$dir/killed/trials.sqlite?mode=ro" "SELECT COUNT(*) FROM trials" 2>/dev/null || echo 0
  else
    echo 0
  fi
}
for attempt in $(seq 1 40); do
  args=()
  [ -f "$dir/killed/trials.sqlite" ] && args=(--resume)
  "$swimbench" run "$dir/refine.yaml" --out "$dir/killed" "${args[@]}" > "$dir/attempt.out" 2>&1 &
  pid=$!
  # Once the run has stored one more trial (whatever the build's speed), kill it 0 to 0.4 s later:
  # inside the next trial, between trials, or while it writes the summary.
  before=$(count)
  while kill -0 "$pid" 2>/dev/null && [ "$(count)" -le "$before" ]; do sleep 0.02; done
  ms=$(( RANDOM % 400 ))
  sleep "0.$(printf %03d "$ms")"
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null || true
    kills=$((kills + 1))
  elif wait "$pid"; then
    break
  else
    echo "attempt $attempt failed:"; cat "$dir/attempt.out"; exit 1
  fi
done
[ -f "$dir/killed/summary.json" ] || { echo "the killed run never finished ($kills kills)"; exit 1; }
query="SELECT trial, kind, parameters, valid, reason, displacement, cost, efficiency, truth_displacement, predicted, details FROM trials ORDER BY trial"
sqlite3 "$dir/reference/trials.sqlite" "$query" > "$dir/reference.rows"
sqlite3 "$dir/killed/trials.sqlite" "$query" > "$dir/killed.rows"
echo "killed $kills times; $(wc -l < "$dir/killed.rows") trials stored, $(wc -l < "$dir/reference.rows") in the reference"
if ! diff "$dir/reference.rows" "$dir/killed.rows"; then
  echo "FAIL: the resumed store differs from the uninterrupted one"; exit 1
fi
[ "$kills" -ge 2 ] || { echo "FAIL: killed only $kills times, the test proves little"; exit 1; }
python3 - "$dir/reference/summary.json" "$dir/killed/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for k in ("open_loop_efficiency", "best_efficiency", "trials", "valid_trials", "best_trial"):
    if a[k] != b[k]: sys.exit("FAIL: summary %s differs: %s vs %s" % (k, a[k], b[k]))
print("summaries agree: open loop %.4f, best %.4f over %d trials" % (a["open_loop_efficiency"], a["best_efficiency"], a["trials"]))
PY
echo PASS
