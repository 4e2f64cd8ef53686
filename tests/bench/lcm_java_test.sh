#!/usr/bin/env bash
# The Java message types, in a private network namespace: lcm-logger records the simulated set
# (plant, actuate, track) with a gait plan and an e-stop; LCM's Java type database (what lcm-spy
# uses) must find every type in swimbench_lcm.jar, and the Java decoder must read every event of
# the log exactly as the Python decoder (scripts/decode_lcm_log.py) does. Then scripts/lcm-spy.sh
# must start lcm-spy on a virtual display, find the types and stay up.
# Usage: lcm_java_test.sh SWIMBENCH EXAMPLES_DIR SWIMBENCH_LCM_JAR LCM_TYPES_DIR DECODE_PY LCM_SPY_SH
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2 jar=$3 types=$4 decode=$5 spy=$6
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
fail=0
cat > "$dir/set.yaml" <<YAML
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:29501@29500", --config, $examples/plant.yaml,
              --write-calibration, $dir/calibration.yaml]
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:29500@29501", --config, $examples/actuate.yaml]
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, $dir/calibration.yaml, --publish, BODY_STATE,
              --out, /dev/null]
    delay: 0.8
YAML
lcm-logger -q "$dir/session.lcm" &
logger=$!
"$swimbench" launch "$dir/set.yaml" --seconds 5 > "$dir/launch.out" 2>&1 &
launch=$!
sleep 1.5
"$swimbench" plan "$examples/serpenoid_low_re_a6.5.json" --period 1.0 --id 5 > /dev/null
sleep 1.5
"$swimbench" estop --reason "java \"types\" test"
wait "$launch" || true
sleep 0.3
kill "$logger"
wait "$logger" || true

javac -nowarn -cp /usr/share/java/lcm.jar -d "$dir/classes" "$(dirname "$0")/DecodeLcmLog.java"
java -cp "/usr/share/java/lcm.jar:$jar:$dir/classes" DecodeLcmLog "$dir/session.lcm" \
  > "$dir/java.jsonl" 2> "$dir/java.err" || { echo "FAIL: the Java decoder failed"; cat "$dir/java.err"; fail=1; }
# The type database says on stdout what it found, before the events.
types_defined=$(find "$examples/../bench/lcm" -name '*.lcm' | wc -l)
grep -q "^Found $types_defined LCM types" "$dir/java.jsonl" ||
  { echo "FAIL: LCM's type database did not find the $types_defined types"; head -3 "$dir/java.jsonl"; fail=1; }
python3 "$decode" --types "$types" "$dir/session.lcm" > "$dir/python.jsonl"
python3 - "$dir/java.jsonl" "$dir/python.jsonl" <<'PY' || fail=1
import json, math, sys
java = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
python = [json.loads(l) for l in open(sys.argv[2])]

def same(a, b):
    if isinstance(b, dict) and set(b) == {"values"}:  # the Python decoder's summary of a long list
        return isinstance(a, list) and len(a) == b["values"]
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return (math.isnan(a) and math.isnan(b)) or float(a) == float(b)
    return a == b

print(len(java), "events in the log,", len(python), "decoded by Python")
ok = len(java) == len(python) and len(java) > 100
for i, (j, p) in enumerate(zip(java, python)):
    if not same(j, p):
        print("FAIL: event", i, "differs:\n  java  ", json.dumps(j)[:300], "\n  python", json.dumps(p)[:300])
        ok = False
        break
seen = {e["type"] for e in java if e["channel"] != "LCM_SELF_TEST"}
wanted = {"camera_image_t", "plant_truth_t", "node_status_t", "actuator_status_t", "body_state_t",
          "gait_plan_t", "estop_t"}
print("types decoded:", " ".join(sorted(seen)))
if "unknown" in seen or not wanted <= seen:
    print("FAIL: types missing or unknown:", " ".join(sorted(wanted - seen)))
    ok = False
estops = [e for e in java if e["type"] == "estop_t"]
if [e["fields"]["reason"] for e in estops] != ['java "types" test']:
    print("FAIL: the e-stop's reason did not come through:", estops)
    ok = False
sys.exit(0 if ok else 1)
PY

set +e
xvfb-run -a timeout 8 bash "$spy" --build "$(dirname "$(dirname "$jar")")" > "$dir/spy.out" 2>&1
rc=$?
set -e
cat "$dir/spy.out"
[ "$rc" -eq 124 ] || { echo "FAIL: lcm-spy did not stay up (status $rc)"; fail=1; }
grep -q "Found $types_defined LCM types" "$dir/spy.out" || { echo "FAIL: lcm-spy did not find the types"; fail=1; }
[ "$fail" -eq 0 ] && echo PASS
