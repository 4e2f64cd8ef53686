#!/usr/bin/env bash
# The kill matrix: `swimbench run --nodes sim` against the simulated set started by
# `swimbench launch`, in a private network namespace; in each row one process gets SIGKILL at a
# random moment of a trial (the plant, the actuate node, the tracker, the run itself), one kills
# the tracker inside the trial's tracked window (launch brings it back in the middle of it), and a
# last row kills the tracker with nothing to restart it. Each row checks and prints:
#   - how soon the robot was safe (vented, or every setpoint at the safe value) after the kill,
#     read from the plant's own PLANT_TRUTH (none when the plant itself was killed);
#   - what became of the trial in flight: invalid with the reason that fits the victim, not
#     recorded (the run killed), or valid with its measurement within 3 % of the plant's truth;
#   - that launch restarted what it owns;
#   - how the run ended, and that `--resume` (after the lab brings a lost node back) finishes the
#     budget with every trial recorded once: none lost, none repeated.
# Usage (as root; it enters its own network namespace):
#   scripts/kill-matrix.sh [BUILD_DIR=build/release] [SEED=1]
#     [ROWS="plant actuate track track-window run track-gone"]
# Exit status 0 when every row passes. About 40 s a row.
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-build/release}" && pwd)
RANDOM=${2:-1}
rows=${3:-plant actuate track track-window run track-gone}
swimbench=$build/swimbench examples=$root/examples budget=4
source "$root/scripts/lcm-netns.sh"
source "$root/scripts/sim-set.sh"
# KEEP=1 keeps the rows' folders (logs, stores, the decoded truth) for a look afterwards.
[ -n "${KEEP:-}" ] && trap 'kill $(jobs -p) 2>/dev/null || true; echo "rows kept in $dir"' EXIT

# Waits at most $2 seconds for process $1 and sets rc to its exit status (124: it was still
# running, and is killed).
wait_for() {
  local deadline=$((SECONDS + $2))
  while kill -0 "$1" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do sleep 0.1; done
  kill -0 "$1" 2>/dev/null && { kill -9 "$1"; wait "$1" 2>/dev/null || true; rc=124; return; }
  rc=0
  wait "$1" || rc=$?
}

# One row: VICTIM (plant, actuate, track, track-window, run, track-gone). Leaves $d/row.json.
row() {
  local victim=$1 d=$dir/$1 node=${1%%-*} restarts=true
  [ "$victim" = track-gone ] && restarts=false
  mkdir -p "$d"
  write_sim_launch "$d/launch.yaml" "$d/calibration.yaml" true "$restarts"
  write_sim_experiment "$d/experiment.yaml" "$budget" false
  lcm-logger -q --channel=PLANT_TRUTH "$d/truth.lcm" &
  local logger=$!
  "$swimbench" launch "$d/launch.yaml" > "$d/launch.log" 2>&1 &
  local launch=$!
  for _ in $(seq 1 100); do [ -f "$d/calibration.yaml" ] && break; sleep 0.1; done
  sleep 1
  "$swimbench" run "$d/experiment.yaml" --out "$d/exp" --nodes sim > "$d/run.out" 2> "$d/run.err" &
  local run=$! deadline=$((SECONDS + 120))
  while [ "$(trials_in "$d/exp")" -lt 1 ] && kill -0 "$run" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do
    sleep 0.05
  done
  # The next trial needs about 0.5 s to get ready, then ramps in (1 s), settles (1 s) and is
  # tracked for 2.1 s: a moment between 0.4 s and 3.9 s into it.
  local delay ms
  delay=$(printf "%d.%03d" $((1 + RANDOM % 3)) $((RANDOM % 500)))
  # track-window: inside the tracked window (about 2.5 s to 4.6 s into the trial), so that the
  # tracker launch restarts comes back in the middle of it.
  if [ "$victim" = track-window ]; then
    ms=$((2700 + RANDOM % 1200))
    delay=$(printf "%d.%03d" $((ms / 1000)) $((ms % 1000)))
  fi
  sleep "$delay"
  local in_flight pid
  in_flight=$(trials_in "$d/exp")
  if [ "$node" = run ]; then pid=$run; else pid=$(pgrep -P "$launch" -f " $node " | head -n 1 || true); fi
  local killed_at
  killed_at=$(date +%s%6N)
  [ -n "$pid" ] && kill -9 "$pid"
  local rc1 rc2=-
  wait_for "$run" 300
  rc1=$rc
  local stored again=""
  stored=$(trials_in "$d/exp")
  [ -f "$d/exp/summary.json" ] && cp "$d/exp/summary.json" "$d/summary-first.json"
  if [ "$victim" = track-gone ]; then  # the lab brings the tracker back
    "$swimbench" track lcm:CAMERA --calib "$d/calibration.yaml" --publish BODY_STATE --out /dev/null \
      > "$d/track-again.log" 2>&1 &
    again=$!
    sleep 1
  fi
  if [ "$rc1" != 0 ]; then
    "$swimbench" run "$d/experiment.yaml" --out "$d/exp" --nodes sim --resume > "$d/resume.out" 2> "$d/resume.err" &
    wait_for $! 300
    rc2=$rc
  fi
  kill -TERM "$launch" 2>/dev/null || true
  wait "$launch" 2>/dev/null || true
  [ -n "$again" ] && { kill -TERM "$again"; wait "$again" 2>/dev/null || true; }
  kill -INT "$logger" 2>/dev/null || true
  wait "$logger" 2>/dev/null || true
  python3 "$root/scripts/decode_lcm_log.py" --types "$build/lcmtypes/python" "$d/truth.lcm" \
    --channel PLANT_TRUTH > "$d/truth.jsonl" 2> /dev/null || true
  python3 "$root/scripts/kill_matrix_row.py" "$d" "$victim" "$budget" "$in_flight" "$killed_at" \
    "${pid:-none}" "$rc1" "$stored" "$rc2" "$delay"
}

for r in $rows; do row "$r" || true; done
python3 "$root/scripts/kill_matrix_row.py" --table "$dir" $rows
