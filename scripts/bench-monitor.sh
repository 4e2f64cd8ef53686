#!/usr/bin/env bash
# The operator page under load, in a private network namespace (run as root):
#   scripts/bench-monitor.sh [BUILD_DIR=build/release] [SECONDS=20] [BROWSERS=2] [VIEWER=browser]
# The simulated set (plant at 60 fps, actuate at 200 Hz, track) swims a serpenoid gait twice for
# SECONDS: once with nobody watching, once with the monitor serving BROWSERS pages. Prints a
# table: actuate's tick lateness (p50, p99), the tracker's frames (valid of all, and per second),
# the monitor's CPU (fraction of one core) and the frames each page showed per second.
# VIEWER browser: headless Chromium pages (needs tests/bench/browser/node_modules, from
# scripts/install-deps.sh); http: scripts/monitor_viewer.py, the page's own requests without a
# browser, as a page on another machine costs the rig.
# MAX_FPS=F: the monitor with --max-fps F. RT=P: the actuate node with --realtime-priority P
# (SCHED_FIFO; needs root).
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
build=$(realpath "${1:-build/release}")
seconds=${2:-20}
browsers=${3:-2}
viewer=${4:-browser}
case "$viewer" in browser) label=browsers ;; http) label="HTTP viewers" ;;
  *) echo "VIEWER: browser or http" >&2; exit 2 ;; esac
cd "$(dirname "$0")/.."
source scripts/lcm-netns.sh
hz=$(getconf CLK_TCK)
echo "| watching | actuate tick lateness | tracker frames | monitor CPU (of one core) | frames shown per page per second |"
echo "|---|---|---|---|---|"
for watchers in 0 "$browsers"; do
  "$build/swimbench" plant --can udp:127.0.0.1:29801@29800 --config examples/plant.yaml \
    --write-calibration "$dir/cal.yaml" --seconds $((seconds + 6)) 2> "$dir/plant.err" &
  "$build/swimbench" actuate --can udp:127.0.0.1:29800@29801 --config examples/actuate.yaml \
    --seconds $((seconds + 6)) ${RT:+--realtime-priority "$RT"} 2> "$dir/actuate.err" &
  sleep 0.8
  "$build/swimbench" track lcm:CAMERA --calib "$dir/cal.yaml" --publish BODY_STATE --out /dev/null \
    2> "$dir/track.err" &
  track=$!
  monitor=""
  if [ "$watchers" -gt 0 ]; then
    "$build/swimbench" monitor --bind 127.0.0.1:18090 --calib "$dir/cal.yaml" ${MAX_FPS:+--max-fps "$MAX_FPS"} \
      2> "$dir/monitor.err" &
    monitor=$!
  fi
  sleep 0.5
  "$build/swimbench" plan examples/serpenoid_low_re_a6.5.json --period 1.0 > /dev/null
  sleep 1
  [ -n "$monitor" ] && { t0=$(awk '{ print $14 + $15 }' "/proc/$monitor/stat"); s0=$(date +%s.%N); }
  rates=() pages=()
  for i in $(seq "$watchers"); do
    if [ "$viewer" = http ]; then
      python3 scripts/monitor_viewer.py 127.0.0.1:18090 "$seconds" > "$dir/watch.$i" &
    else
      node tests/bench/browser/monitor_watch.mjs http://127.0.0.1:18090/ "$seconds" > "$dir/watch.$i" &
    fi
    pages+=($!)
  done
  sleep "$seconds"
  [ "${#pages[@]}" -gt 0 ] && { wait "${pages[@]}" || true; }
  cpu="-"
  if [ -n "$monitor" ]; then
    t1=$(awk '{ print $14 + $15 }' "/proc/$monitor/stat"); s1=$(date +%s.%N)
    cpu=$(awk -v t="$((t1 - t0))" -v hz="$hz" -v a="$s0" -v b="$s1" 'BEGIN { printf "%.3f", t / hz / (b - a) }')
    kill -TERM "$monitor"; wait "$monitor" || true
    for i in $(seq "$watchers"); do rates+=("$(cat "$dir/watch.$i")"); done
  fi
  kill -TERM "$track"; wait "$track" || true
  wait || true
  lateness=$(sed -n 's/.*tick lateness: \(.*\)$/\1/p' "$dir/actuate.err" | tail -1)
  frames=$(sed -n 's/.* \([0-9]* frames from LCM[^,]*\).*, \([0-9]* valid\).*(\([0-9.]*\) frames\/s).*/\2 of \1, \3\/s/p' "$dir/track.err" | tail -1)
  echo "| $watchers $label | $lateness | $frames | $cpu | ${rates[*]:--} |"
done
