#!/usr/bin/env bash
# The operator page, in a private network namespace, against the simulated set running an experiment:
# headless Chromium (tests/bench/browser/monitor_page_check.mjs) must see camera frames that
# change, every node's status, the commanded curvature beside the measured one, and the trials of
# a `swimbench run --nodes sim` as they run and end; its click on the e-stop must stop the plant's controller
# within 150 ms of the click (the first PLANT_TRUTH that says so, by the clock both share); then
# at least 20 malformed or unserved requests are refused (4xx, counted) and the server stays up;
# four pages may follow the live view at once, a fifth is refused (503) and the state stays served.
# A --bind or --actuate file it cannot use is refused with status 2.
# Usage: monitor_test.sh SWIMBENCH EXAMPLES_DIR BROWSER_DIR LCM_TYPES_DIR DECODE_PY
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2 browser=$3 types=$4 decode=$5
[ -d "$browser/node_modules/puppeteer-core" ] || {
  echo "FAIL: puppeteer-core is not installed in $browser (scripts/install-deps.sh runs npm ci there)"
  exit 1
}
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
fail=0
port=18080
cat > "$dir/set.yaml" <<YAML
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:29701@29700", --config, $examples/plant.yaml,
              --write-calibration, $dir/calibration.yaml]
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:29700@29701", --config, $examples/actuate.yaml]
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, $dir/calibration.yaml, --publish, BODY_STATE,
              --out, /dev/null]
    delay: 0.8
  - name: monitor
    command: [swimbench, monitor, --bind, "127.0.0.1:$port", --calib, $dir/calibration.yaml,
              --actuate, $examples/actuate.yaml${MONITOR_MAX_FPS:+, --max-fps, $MONITOR_MAX_FPS}]
    delay: 1.0
YAML
# Until something listens on loopback port $1, at most $2 tenths of a second (a sanitizer build on
# a loaded machine starts slowly).
wait_listening() {
  for _ in $(seq "$2"); do
    python3 -c "import socket, sys; socket.create_connection(('127.0.0.1', int(sys.argv[1])), 1)" \
      "$1" 2> /dev/null && return 0
    sleep 0.1
  done
}
lcm-logger -q "$dir/session.lcm" &
logger=$!
"$swimbench" launch "$dir/set.yaml" --seconds 90 --log-dir "$dir/logs" > /dev/null 2>&1 &
launch=$!
sleep 1.5
# The set's monitor may take seconds more to listen: under the sanitizers on a loaded machine it
# did so 4.5 s after launch started it, and the page's first request was refused.
wait_listening $port 200
# A running experiment drives the robot (the page must show its trials as they run and end).
cat > "$dir/experiment.yaml" <<YAML
plant: $examples/plant.yaml
actuate: $examples/actuate.yaml
gait: $examples/two_mode_low_re.json
period_s: 1.0
trials: 3
measure_cycles: 2
identify: false
grade: false
YAML
"$swimbench" run "$dir/experiment.yaml" --out "$dir/exp" --nodes sim > "$dir/run.out" 2> "$dir/run.err" &
run=$!
EXPECT_RUN=1 SCREENSHOT=${SCREENSHOT:-} node "$browser/monitor_page_check.mjs" "http://127.0.0.1:$port/" plant actuate track \
  > "$dir/browser.json" 2> "$dir/browser.err" || { echo "FAIL: the page check failed"; fail=1; }
wait "$run" || true  # the page's e-stop ends it (status 3)
# What the experiment said, and its nodes' last words, when the page did not see it through.
if [ "$fail" -ne 0 ]; then
  echo "--- swimbench run (stdout, stderr):"; cat "$dir/run.out" "$dir/run.err"
  for f in "$dir"/logs/*.log; do echo "--- $f (last lines):"; tail -n 15 "$f"; done
fi
cat "$dir/browser.json" "$dir/browser.err"
sleep 0.5
python3 "$(dirname "$0")/monitor_bad_requests.py" 127.0.0.1 $port || { echo "FAIL: bad requests"; fail=1; }
python3 "$(dirname "$0")/monitor_live_views.py" 127.0.0.1 $port 4 || { echo "FAIL: the live views' limit"; fail=1; }
# --max-fps holds every page to that rate (a viewer making the page's requests, for 3 s).
"$swimbench" monitor --bind 127.0.0.1:$((port + 1)) --max-fps 10 --seconds 60 2> "$dir/capped.err" &
capped=$!
wait_listening $((port + 1)) 100
rate=$(python3 "$(dirname "$0")/../../scripts/monitor_viewer.py" 127.0.0.1:$((port + 1)) 3) || rate=0
echo "a page of a monitor with --max-fps 10: $rate frames a second"
awk -v r="$rate" 'BEGIN { exit !(r > 0 && r <= 10.5) }' || { echo "FAIL: --max-fps 10 gave $rate"; fail=1; }
kill -TERM "$capped"; wait "$capped" || true
kill -TERM "$launch"
wait "$launch" || true
sleep 0.3
kill "$logger"; wait "$logger" || true
cat "$dir/logs/monitor.log"

python3 "$decode" --types "$types" --channel PLANT_TRUTH "$dir/session.lcm" > "$dir/truth.jsonl"
python3 - "$dir/browser.json" "$dir/truth.jsonl" <<'PY' || fail=1
import json, sys
seen = json.load(open(sys.argv[1]))
click = seen.get("click_utime")
if not click:
    print("FAIL: the page never clicked the e-stop"); sys.exit(1)
truth = [json.loads(l) for l in open(sys.argv[2])]
before = [t for t in truth if t["fields"]["utime"] < click]
if not before or before[-1]["names"]["controller_state"] != "OPERATIONAL":
    print("FAIL: the plant was not operational before the click"); sys.exit(1)
after = [t for t in truth if t["fields"]["utime"] >= click and t["names"]["controller_state"] == "STOPPED"]
if not after:
    print("FAIL: no PLANT_TRUTH after the click says the controller stopped"); sys.exit(1)
latency_ms = (after[0]["fields"]["utime"] - click) / 1000
print(f"e-stop click to a stopped controller in PLANT_TRUTH: {latency_ms:.1f} ms "
      f"(vent reason: {after[0]['names']['vent_reason']})")
sys.exit(0 if latency_ms < 150 else 1)
PY

set +e
"$swimbench" monitor --bind nonsense > /dev/null 2> "$dir/bad.err"; rc1=$?
"$swimbench" monitor --bind 127.0.0.1:99999 > /dev/null 2>> "$dir/bad.err"; rc2=$?
printf 'actuators:\n  count: two\n' > "$dir/bad-actuate.yaml"
"$swimbench" monitor --actuate "$dir/bad-actuate.yaml" --seconds 1 > /dev/null 2>> "$dir/bad.err"; rc3=$?
set -e
cat "$dir/bad.err"
[ "$rc1$rc2$rc3" = 222 ] || { echo "FAIL: bad --bind, --actuate gave $rc1 $rc2 $rc3, expected 2 2 2"; fail=1; }
grep -q "bad-actuate.yaml" "$dir/bad.err" || { echo "FAIL: the bad actuate file is not named"; fail=1; }
[ "$fail" -eq 0 ] && echo PASS
