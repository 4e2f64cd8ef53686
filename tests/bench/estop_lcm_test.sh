#!/usr/bin/env bash
# The e-stop over LCM, in a private network namespace: `swimbench estop` published while
# (1) an experiment runs with --lcm-url: the trial in flight is recorded invalid with the e-stop's
# source and reason, the run stops with status 3, and --resume then finishes the budget; and
# (2) actuate drives the simulated plant: actuate vents at once and the plant's controller ends
# stopped by the e-stop, not by its watchdog.
# Usage: estop_lcm_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
cat > "$dir/exp.yaml" <<YAML
plant: $examples/mismatch-plant.yaml
actuate: $examples/mismatch-actuate.yaml
gait: $examples/two_mode_low_re.json
trials: 5
measure_cycles: 2
grade: false
YAML
# Read-only: a read-write probe creates the file when it runs before the store exists.
count() { sqlite3 "file:$dir/exp/trials.sqlite?mode=ro" "SELECT COUNT(*) FROM trials" 2>/dev/null || echo 0; }
"$swimbench" run "$dir/exp.yaml" --out "$dir/exp" --lcm-url "$LCM_DEFAULT_URL" > "$dir/run.out" 2>&1 &
run=$!
for _ in $(seq 1 600); do [ "$(count)" -ge 1 ] && break; sleep 0.05; done
[ "$(count)" -ge 1 ] || { echo "FAIL: no trial stored"; cat "$dir/run.out"; exit 1; }
"$swimbench" estop --reason "operator test"
set +e
wait "$run"
rc=$?
set -e
cat "$dir/run.out" | grep -v "^trial" || true
[ "$rc" -eq 3 ] || { echo "FAIL: run exited $rc after the e-stop, expected 3"; exit 1; }
last=$(sqlite3 "$dir/exp/trials.sqlite" "SELECT valid || '|' || reason FROM trials ORDER BY trial DESC LIMIT 1")
echo "last trial: $last"
case "$last" in
  "0|e-stop (LCM ESTOP from swimbench estop on "*": operator test)") ;;
  *) echo "FAIL: the aborted trial does not say why"; exit 1;;
esac
stored=$(count)
"$swimbench" run "$dir/exp.yaml" --out "$dir/exp" --resume > "$dir/resume.out" 2>&1
[ "$(count)" -eq 5 ] || { echo "FAIL: resume left $(count) trials, expected 5"; exit 1; }
echo "stopped after $stored trials; resumed to 5: CHECK PASS experiment"

"$swimbench" plant --can udp:127.0.0.1:29201@29200 --config "$examples/plant.yaml" --seconds 4 2> "$dir/plant.err" &
plant=$!
"$swimbench" actuate --can udp:127.0.0.1:29200@29201 --config "$examples/actuate.yaml" --seconds 4 2> "$dir/actuate.err" &
actuate=$!
sleep 0.5
"$swimbench" plan "$examples/serpenoid_low_re_a6.5.json" --period 1.0 --id 1 > /dev/null
sleep 1.5
"$swimbench" estop --reason "operator test"
wait "$actuate" "$plant"
cat "$dir/actuate.err" "$dir/plant.err"
grep -q "e-stop from swimbench estop on .*: operator test; actuators vented" "$dir/actuate.err" || {
  echo "FAIL: actuate did not vent on ESTOP"; exit 1; }
grep -q "controller stopped (e-stop)" "$dir/plant.err" || {
  echo "FAIL: the plant's controller did not end stopped by the e-stop"; exit 1; }
echo "CHECK PASS actuate"
echo PASS
