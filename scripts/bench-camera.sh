#!/usr/bin/env bash
# The camera node's cost, in a private network namespace (run as root):
#   scripts/bench-camera.sh [BUILD_DIR=build/release] [SECONDS=10] [FPS=60] [RUNS=3]
# Publishes SECONDS of rendered 640x480 frames at FPS (a folder paced as a camera would be),
# raw and as JPEG at quality 80, with a tracker on lcm:CAMERA as the receiver; prints a table of
# the camera node's CPU (fraction of one core, user + system, median of RUNS), the mean bytes a
# frame and how many of the frames the tracker received. Both rows include reading each PNG from the folder, which
# a V4L2 camera does not cost: the JPEG row less the raw row is what the compression costs.
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
build=$(realpath "${1:-build/release}")
seconds=${2:-10}
fps=${3:-60}
runs=${4:-3}
cd "$(dirname "$0")/.."
source scripts/lcm-netns.sh
frames=$((seconds * fps))
"$build/swimbench" render --out "$dir/r" --frames "$frames" --fps "$fps" > /dev/null
hz=$(getconf CLK_TCK)
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
echo "| camera node, 640x480 at $fps fps | CPU (of one core) | bytes a frame | frames the tracker got |"
echo "|---|---|---|---|"
for mode in raw jpeg; do
  args=()
  [ "$mode" = jpeg ] && args=(--jpeg 80)
  cpu=() bytes="" got=()
  for _ in $(seq "$runs"); do
    "$build/swimbench" track lcm:CAMERA --calib "$dir/r/calibration.yaml" \
      --background "$dir/r/background.png" --max-frames "$frames" --out /dev/null 2> "$dir/track.err" &
    track=$!
    sleep 1
    "$build/swimbench" camera "$dir/r/frames" --folder-fps "$fps" "${args[@]}" 2> "$dir/camera.err" &
    camera=$!
    sleep 0.5
    t0=$(awk '{ print $14 + $15 }' "/proc/$camera/stat"); s0=$(date +%s.%N)
    sleep $((seconds - 2))
    t1=$(awk '{ print $14 + $15 }' "/proc/$camera/stat"); s1=$(date +%s.%N)
    wait "$camera"
    sleep 1
    kill -TERM "$track" 2> /dev/null || true
    wait "$track" || true
    cpu+=("$(awk -v t="$((t1 - t0))" -v hz="$hz" -v a="$s0" -v b="$s1" 'BEGIN { printf "%.3f", t / hz / (b - a) }')")
    bytes=$(sed -n 's/.*mean \([0-9]*\) bytes a frame.*/\1/p' "$dir/camera.err")
    got+=("$(sed -n 's/.* \([0-9]*\) frames from LCM.*/\1/p' "$dir/track.err" | tail -1)")
  done
  echo "| $mode | $(printf '%s\n' "${cpu[@]}" | median) | $bytes | $(printf '%s\n' "${got[@]}" | median) of $frames |"
done
