#!/usr/bin/env bash
# actuate and plant, two processes over the UDP CAN transport plus LCM, in a private network
# namespace: a GAIT_PLAN from a gait file makes the simulated robot swim; a malformed
# ACTUATOR_COMMAND is refused and counted; then actuate is killed with SIGKILL mid-gait and the
# plant's controller must vent within its watchdog (150 ms; PLANT_TRUTH comes at 60 Hz, so the
# bound checked is 150 + 17 ms + 10 ms of scheduling). Three runs; the vent latencies are printed.
# Usage: actuate_plant_test.sh SWIMBENCH PLANT_YAML ACTUATE_YAML GAIT_FILE PYTHON_TYPES DECODER
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 plant_yaml=$2 actuate_yaml=$3 gait=$4 types=$5 decoder=$6
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
status=0
for run in 1 2 3; do
  lcm-logger -q "$dir/run$run.lcm" &
  logger=$!
  sleep 0.3
  "$swimbench" plant --can udp:127.0.0.1:29101@29100 --config "$plant_yaml" --seconds 6 2> "$dir/plant.err" &
  plant=$!
  "$swimbench" actuate --can udp:127.0.0.1:29100@29101 --config "$actuate_yaml" 2> "$dir/actuate.err" &
  actuate=$!
  sleep 0.5
  "$swimbench" plan "$gait" --period 1.0 --id "$run" > /dev/null
  # A command for 5 actuators (there are 2) and one with a NaN: both refused, counted.
  python3 - "$types" <<'PY'
import socket, struct, sys, time
sys.path.insert(0, sys.argv[1])
from swimbench_lcm.actuator_command_t import actuator_command_t
def publish(channel, data, seq):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
    s.sendto(struct.pack(">II", 0x4c433032, seq) + channel.encode() + b"\0" + data, ("239.255.76.67", 7667))
now = int(time.time() * 1e6)
for seq, (count, values) in enumerate([(5, [0.1] * 5), (2, [float("nan"), 0.0])]):
    m = actuator_command_t()
    m.utime, m.expires_utime, m.count, m.setpoint = now, now + 200000, count, values
    publish("ACTUATOR_COMMAND", m.encode(), seq)
PY
  sleep 3.2
  killed=$(date +%s%6N)
  if ! kill -9 "$actuate" 2>/dev/null; then
    echo "run $run: actuate had already exited:"; cat "$dir/actuate.err"; status=1
  fi
  wait "$actuate" 2>/dev/null || true
  wait "$plant"
  sleep 0.2
  kill -INT "$logger"; wait "$logger" || true
  python3 "$decoder" --types "$types" "$dir/run$run.lcm" > "$dir/run$run.jsonl"
  python3 - "$dir/run$run.jsonl" "$killed" "$run" <<'PY' || status=1
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
killed, run = int(sys.argv[2]), sys.argv[3]
truth = [{**e["fields"], **e["names"]} for e in ev if e["channel"] == "PLANT_TRUTH"]
status = [{**e["fields"], **e["names"]} for e in ev if e["channel"] == "ACTUATOR_STATUS"]
fail = []
before = [t for t in truth if t["utime"] < killed]
after = [t for t in truth if t["utime"] >= killed]
if not before or before[-1]["controller_state"] != "OPERATIONAL":
    fail.append("controller not operational before the kill: %s" % (before[-1]["controller_state"] if before else "no truth"))
swim = [t for t in before if t["controller_state"] == "OPERATIONAL"]
if swim:
    d = math.hypot(swim[-1]["pose"][0] - swim[0]["pose"][0], swim[-1]["pose"][1] - swim[0]["pose"][1])
    print("run %s: swam %.3f m in %.1f s under the plan" % (run, d, (swim[-1]["utime"] - swim[0]["utime"]) / 1e6))
    if d < 0.05: fail.append("swam only %.3f m" % d)
stopped = [t for t in after if t["controller_state"] == "STOPPED"]
if not stopped:
    fail.append("never vented after the kill")
else:
    latency = (stopped[0]["utime"] - killed) / 1000.0
    print("run %s: vent seen %.1f ms after SIGKILL (%s)" % (run, latency, stopped[0]["vent_reason"]))
    if latency > 177: fail.append("vent %.1f ms after the kill" % latency)
    if abs(stopped[-1]["setpoint"][0]) > 0 or abs(stopped[-1]["setpoint"][1]) > 0: fail.append("setpoints not safe after the vent")
if not status or max(s["commands_rejected"] for s in status) < 2:
    fail.append("malformed ACTUATOR_COMMANDs not refused and counted: %s" % (status[-1]["commands_rejected"] if status else "no status"))
if status and not any(s["plan_id"] == int(run) and s["client_state"] == "STREAMING" for s in status):
    fail.append("ACTUATOR_STATUS never showed the plan streaming")
print("\n".join(fail) if fail else "run %s PASS" % run)
sys.exit(1 if fail else 0)
PY
done
exit $status
