#!/usr/bin/env bash
# Two simulated rigs on one network (one namespace, one multicast group), told apart only by their
# channel prefix: rig 1's from its launch file (channel_prefix: RIG1_), rig 2's from the command
# line (--channel-prefix RIG2_). A gait plan for rig 1 and an e-stop for rig 2 (given through
# SWIMBENCH_CHANNEL_PREFIX) reach only their own rig; every channel on the wire carries a prefix;
# with "run", a closed-loop run on rig 1 (--nodes sim) measures what rig 1's plant did while rig 2
# swims another gait. Prefixes that are no word are refused with status 2.
# Usage: two_rigs_lcm_test.sh SWIMBENCH EXAMPLES_DIR [run]
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
swimbench=$1 examples=$2 with_run=${3:-}
source "$(dirname "$0")/../../scripts/lcm-netns.sh"
fail=0
rig() {  # rig FILE PORT_BASE [PREFIX_LINE]
  cat > "$1" <<YAML
${3:-}
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:$(($2 + 1))@$2", --config,
              $examples/mismatch-plant.yaml, --write-calibration, $1.calibration.yaml]
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:$2@$(($2 + 1))", --config,
              $examples/mismatch-actuate.yaml]
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, $1.calibration.yaml, --publish, BODY_STATE,
              --out, /dev/null]
    delay: 0.8
YAML
}
rig "$dir/rig1.yaml" 29600 "channel_prefix: RIG1_"
rig "$dir/rig2.yaml" 29610
seconds=30  # a bound: the script stops both sets itself
[ "$with_run" = run ] && seconds=120
lcm-logger -q "$dir/session.lcm" &
logger=$!
"$swimbench" launch "$dir/rig1.yaml" --seconds $seconds --log-dir "$dir/rig1" > /dev/null 2>&1 &
one=$!
"$swimbench" launch "$dir/rig2.yaml" --seconds $seconds --log-dir "$dir/rig2" --channel-prefix RIG2_ \
  > /dev/null 2>&1 &
two=$!
sleep 1.5
if [ "$with_run" = run ]; then
  "$swimbench" plan "$examples/serpenoid_low_re_a4.json" --period 0.8 --id 22 --channel-prefix RIG2_ \
    > /dev/null
  cat > "$dir/experiment.yaml" <<YAML
plant: $examples/mismatch-plant.yaml
actuate: $examples/mismatch-actuate.yaml
gait: $examples/two_mode_low_re.json
period_s: 1.0
trials: 2
measure_cycles: 2
identify: false
grade: false
YAML
  "$swimbench" run "$dir/experiment.yaml" --out "$dir/exp" --nodes sim --channel-prefix RIG1_ \
    > "$dir/run.out" 2> "$dir/run.err" || { echo "FAIL: the run on rig 1 failed"; cat "$dir/run.err"; fail=1; }
  rows=$(sqlite3 "$dir/exp/trials.sqlite" \
    "SELECT trial || ' ' || valid || ' ' || displacement || ' ' || truth_displacement FROM trials")
  echo "rig 1's trials (trial, valid, measured, truth):"; echo "$rows"
  [ "$(wc -l <<< "$rows")" -eq 2 ] || { echo "FAIL: not 2 trials"; fail=1; }
  while read -r n valid measured truth; do
    awk -v v="$valid" -v m="$measured" -v t="$truth" \
      'BEGIN { exit !(v == 1 && t > 0.005 && (m - t) / t < 0.05 && (t - m) / t < 0.05) }' ||
      { echo "FAIL: trial $n is not rig 1's swimming as its camera measured it"; fail=1; }
  done <<< "$rows"
  sleep 2.5  # the run's hold on rig 1's actuate node lapses (one commander at a time)
fi
"$swimbench" plan "$examples/serpenoid_low_re_a6.5.json" --period 1.0 --id 11 --channel-prefix RIG1_ \
  > /dev/null
sleep 1
SWIMBENCH_CHANNEL_PREFIX=RIG2_ "$swimbench" estop --reason "rig 2 only"
sleep 1
kill -TERM "$one" "$two"
wait "$one" "$two" || true
sleep 0.3
kill "$logger"
wait "$logger" || true
grep -q "GAIT_PLAN 11 from" "$dir/rig1/actuate.log" || { echo "FAIL: rig 1 did not get its plan"; fail=1; }
! grep -q "GAIT_PLAN 11 from" "$dir/rig2/actuate.log" || { echo "FAIL: rig 2 took rig 1's plan"; fail=1; }
grep -q "rig 2 only; actuators vented" "$dir/rig2/actuate.log" || { echo "FAIL: rig 2 did not vent"; fail=1; }
! grep -q "e-stop" "$dir/rig1/actuate.log" "$dir/rig1/plant.log" ||
  { echo "FAIL: rig 1 heard rig 2's e-stop"; grep "e-stop" "$dir/rig1/"*.log; fail=1; }
grep -q "channel prefix RIG1_" "$dir/rig1/launch.log" && grep -q "channel prefix RIG2_" "$dir/rig2/launch.log" ||
  { echo "FAIL: a launcher does not say its prefix"; fail=1; }
channels=$("$swimbench" timeline "$dir/session.lcm" 2> /dev/null | awk '{ print $3 }' | sort | uniq -c)
echo "$channels"
for c in CAMERA PLANT_TRUTH BODY_STATE ACTUATOR_STATUS NODE_STATUS GAIT_PLAN; do
  grep -q " RIG1_$c$" <<< "$channels" || { echo "FAIL: no RIG1_$c on the wire"; fail=1; }
done
for c in CAMERA ACTUATOR_STATUS NODE_STATUS ESTOP BODY_STATE; do
  grep -q " RIG2_$c$" <<< "$channels" || { echo "FAIL: no RIG2_$c on the wire"; fail=1; }
done
# LCM_SELF_TEST is LCM's own (its library checks that it hears itself), not a rig's.
if grep -v " LCM_SELF_TEST$" <<< "$channels" | grep -vqE " RIG[12]_[A-Z_]+$"; then echo "FAIL: a channel without a rig's prefix"; fail=1; fi

for bad in "RIG 1" "a-b" "$(printf 'x%.0s' $(seq 1 33))"; do
  set +e
  "$swimbench" estop --channel-prefix "$bad" > /dev/null 2> "$dir/bad.err"; rc1=$?
  SWIMBENCH_CHANNEL_PREFIX="$bad" "$swimbench" estop > /dev/null 2>> "$dir/bad.err"; rc2=$?
  printf 'channel_prefix: "%s"\nnodes: [{name: a, command: [true]}]\n' "$bad" > "$dir/bad.yaml"
  "$swimbench" launch "$dir/bad.yaml" --seconds 1 > /dev/null 2>> "$dir/bad.err"; rc3=$?
  set -e
  [ "$rc1$rc2$rc3" = 222 ] || { echo "FAIL: prefix '$bad' gave $rc1 $rc2 $rc3, expected 2 2 2"; cat "$dir/bad.err"; fail=1; }
  [ "$(grep -c "channel prefix has" "$dir/bad.err")" -eq 3 ] || { echo "FAIL: no reason given"; cat "$dir/bad.err"; fail=1; }
done
[ "$fail" -eq 0 ] && echo PASS
