#!/usr/bin/env bash
# The actuate node killed (SIGKILL, and nothing restarts it) during `swimbench demo --multiprocess`:
# the trial in flight is aborted and recorded invalid, the next two cannot start, and the
# experiment stops there (exit status 1, `rig_lost` and the reason in summary.json) instead of
# spending the rest of its budget on trials that cannot run; what was recorded stays.
# Usage: rig_lost_test.sh SWIMBENCH
set -euo pipefail
swimbench=$1
dir=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir" || true' EXIT
budget=12
"$swimbench" demo --multiprocess --out "$dir/demo" --trials $budget > "$dir/out" 2> "$dir/err" &
demo=$!
# (sqlite3 would create the store if asked before the experiment does.)
count() {
  [ -f "$dir/demo/trials.sqlite" ] || { echo 0; return; }
  sqlite3 "file:$dir/demo/trials.sqlite?mode=ro" "SELECT COUNT(*) FROM trials" 2>/dev/null || echo 0
}
deadline=$((SECONDS + 300))
while [ "$(count)" -lt 2 ]; do
  kill -0 "$demo" 2>/dev/null || { echo "FAIL: the demo ended early"; cat "$dir/out" "$dir/err"; exit 1; }
  [ "$SECONDS" -lt "$deadline" ] || { echo "FAIL: no second trial within 300 s"; exit 1; }
  sleep 0.2
done
# The demo re-executes itself inside its network namespace under the same PID; its nodes are
# its children.
actuate=$(pgrep -P "$demo" -f " actuate " | head -n 1)
[ -n "$actuate" ] || { echo "FAIL: no actuate node under the demo"; ps -ef --forest | tail -20; exit 1; }
sleep 1
kill -9 "$actuate"
killed_at=$SECONDS
set +e
wait "$demo"
rc=$?
set -e
echo "demo exited $rc, $((SECONDS - killed_at)) s after the kill"
grep -v "^trial" "$dir/err" | tail -n 5 || true
[ "$rc" -eq 1 ] || { echo "FAIL: exit status $rc, expected 1"; tail -n 20 "$dir/out" "$dir/err"; exit 1; }
python3 - "$dir/demo" "$budget" <<'PY'
import json, sqlite3, sys
d, budget = sys.argv[1], int(sys.argv[2])
s = json.load(open(d + "/summary.json"))
rows = sqlite3.connect(d + "/trials.sqlite").execute(
    "SELECT trial, valid, reason FROM trials ORDER BY trial").fetchall()
for r in rows: print("trial %d: %s %s" % (r[0] + 1, "valid" if r[1] else "invalid", r[2]))
fail = []
if not (s.get("stopped") and s.get("rig_lost")): fail.append("summary: stopped %s, rig_lost %s" % (s.get("stopped"), s.get("rig_lost")))
if "not streaming" not in s.get("stop_reason", ""): fail.append("stop reason: %r" % s.get("stop_reason"))
if len(rows) >= budget: fail.append("the whole budget was spent")
if len(rows) < 4 or not rows[0][1] or not rows[1][1]: fail.append("the trials before the kill are not all there and valid")
if any(v for _, v, _ in rows[-2:]) or any("not streaming" not in why for _, _, why in rows[-2:]):
    fail.append("the last two trials are not the two that could not start")
if s.get("trials") != len(rows): fail.append("summary counts %s trials, the store %d" % (s.get("trials"), len(rows)))
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
