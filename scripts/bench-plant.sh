#!/usr/bin/env bash
# The simulated set's performance, in a private network namespace (run as root):
#   scripts/bench-plant.sh [BUILD_DIR=build/release] [SECONDS=10] [PLANT=examples/plant.yaml]
# plant + actuate over the UDP CAN transport and LCM running a serpenoid gait plan; prints the
# plant's CPU use (fraction of one core), the CAMERA and PLANT_TRUTH latency from publish to
# receipt (p50, p99, max), and how evenly actuate's 200 Hz command stream reaches the robot's
# controller inside the plant (end to end: actuate's loop, UDP, the plant's loop; the plant
# prints it on exit). The client alone is measured by scripts/bench-can-jitter.sh.
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
build=${1:-build/release}
seconds=${2:-10}
plant_config=${3:-examples/plant.yaml}
cd "$(dirname "$0")/.."
source scripts/lcm-netns.sh
"$build/swimbench" plant --can udp:127.0.0.1:29101@29100 --config "$plant_config" --seconds $((seconds + 3)) 2> "$dir/plant.err" &
plant=$!
"$build/swimbench" actuate --can udp:127.0.0.1:29100@29101 --config examples/actuate.yaml --seconds $((seconds + 3)) 2> "$dir/actuate.err" &
sleep 0.5
"$build/swimbench" plan examples/serpenoid_low_re_a6.5.json --period 1.0 > /dev/null
sleep 0.5
ticks() { awk '{print $14 + $15}' "/proc/$plant/stat"; }
t0=$(ticks); s0=$(date +%s.%N)
"$build/benchmarks/bench_lcm_latency" --seconds "$seconds" --channel CAMERA &
"$build/benchmarks/bench_lcm_latency" --seconds "$seconds" --channel PLANT_TRUTH
wait %3 2>/dev/null || true
t1=$(ticks); s1=$(date +%s.%N)
hz=$(getconf CLK_TCK)
awk -v t="$((t1 - t0))" -v hz="$hz" -v a="$s0" -v b="$s1" 'BEGIN { printf "| plant CPU use | %.3f of one core at 60 fps |\n", t / hz / (b - a) }'
wait
sed -n 's/^tick lateness: \(.*\)$/| actuate tick lateness, 200 Hz | \1 |/p' "$dir/actuate.err"
sed -n 's/^command stream: \(.*\)$/| command stream at the robot, 200 Hz | \1 |/p' "$dir/plant.err"
sed -n 's/^physics tick lateness: \(.*\)$/| plant physics tick lateness, 1 kHz | \1 |/p' "$dir/plant.err"
