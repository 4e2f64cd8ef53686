#!/usr/bin/env bash
# The soak: the simulated set (`swimbench launch`: plant, actuate, track) and closed-loop
# experiments over LCM (`swimbench run --nodes sim`, one after another) for MINUTES, in a private
# network namespace, with a CPU hog sharing the core that the plant and the tracker are pinned to.
# It prints, per node, resident memory and open descriptors after the first trial and at the end,
# the camera frames the tracker never got, the actuate node's command tick lateness and the
# plant's physics tick lateness (p50, p99, max), and the trials run. It fails when a node dies, a
# node's resident memory grows by 1 % or more, a node's descriptors grow, or a command tick is
# ever later than the controller's 150 ms watchdog.
# Usage (as root): scripts/soak.sh MINUTES [BUILD_DIR=build/release]
set -euo pipefail
if [ "${SWIMBENCH_IN_NETNS:-}" != 1 ]; then
  exec unshare -n env SWIMBENCH_IN_NETNS=1 bash "$0" "$@"
fi
minutes=${1:?usage: soak.sh MINUTES [BUILD_DIR]}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${2:-build/release}" && pwd)
swimbench=$build/swimbench examples=$root/examples
source "$root/scripts/lcm-netns.sh"
source "$root/scripts/sim-set.sh"
[ -n "${KEEP:-}" ] && trap 'kill $(jobs -p) 2>/dev/null || true; echo "soak kept in $dir"' EXIT

# Nothing restarts a node here: one that dies fails the soak.
write_sim_launch "$dir/launch.yaml" "$dir/calibration.yaml" false false
write_sim_experiment "$dir/experiment.yaml" 1000 true

"$swimbench" launch "$dir/launch.yaml" > "$dir/launch.log" 2>&1 &
launch=$!
for _ in $(seq 1 100); do [ -f "$dir/calibration.yaml" ] && break; sleep 0.1; done
sleep 1.5
declare -A pid
for n in plant actuate track; do
  pid[$n]=$(pgrep -P "$launch" -f " $n " | head -n 1 || true)
  [ -n "${pid[$n]}" ] || { echo "FAIL: no $n node"; cat "$dir/launch.log"; exit 1; }
done
# The hog and the two nodes that do the most work share the last core; actuate and the run keep
# the others (on a one-core machine everything shares it).
core=$(( $(nproc) - 1 ))
sh -c 'while :; do :; done' &
hog=$!
taskset -pc "$core" "$hog" > /dev/null
taskset -a -pc "$core" "${pid[plant]}" > /dev/null
taskset -a -pc "$core" "${pid[track]}" > /dev/null

sample() {  # LABEL: one line per process: label name rss_kB fds
  local n p
  for n in plant actuate track run; do
    p=${pid[$n]:-}
    [ -n "$p" ] && [ -d "/proc/$p" ] || continue
    echo "$1 $n $(awk '/^VmRSS/ {print $2}' "/proc/$p/status") $(ls "/proc/$p/fd" | wc -l)"
  done >> "$dir/samples.txt"
}

end=$((SECONDS + minutes * 60))
experiments=0 sampled=0
: > "$dir/trials.txt"
while [ "$SECONDS" -lt "$end" ]; do
  experiments=$((experiments + 1))
  out=$dir/exp$experiments
  "$swimbench" run "$dir/experiment.yaml" --out "$out" --nodes sim > "$out.out" 2> "$out.err" &
  pid[run]=$!
  while kill -0 "${pid[run]}" 2>/dev/null && [ "$SECONDS" -lt "$end" ]; do
    if [ "$sampled" = 0 ] && [ -f "$out/trials.sqlite" ] && [ "$(trials_in "$out")" -ge 1 ]; then
      sample start
      sampled=1
    fi
    sleep 1
  done
  [ "$sampled" = 1 ] && [ "$SECONDS" -ge "$end" ] && sample end
  kill -INT "${pid[run]}" 2>/dev/null || true
  rc=0
  wait "${pid[run]}" || rc=$?
  echo "$out $rc $(trials_in "$out") $(sqlite3 "file:$out/trials.sqlite?mode=ro" "SELECT COUNT(*) FROM trials WHERE valid = 1" 2>/dev/null || echo 0)" >> "$dir/trials.txt"
done
kill "$hog"
wait "$hog" 2>/dev/null || true
kill -TERM "$launch"
wait "$launch" || true
python3 - "$dir" "$minutes" <<'PY'
import re, sys
d, minutes = sys.argv[1], sys.argv[2]
log = open(d + "/launch.log").read()
fail = []
for n in ("plant", "actuate", "track"):
    if re.search(r"\[launch\] %s (exited|killed)" % n, log):
        fail.append("the %s node died during the soak" % n)
samples = {}
for line in open(d + "/samples.txt"):
    label, name, rss, fds = line.split()
    samples[(label, name)] = (int(rss), int(fds))
print("soak of %s minutes, CPU hog on the plant's and the tracker's core\n" % minutes)
print("| process | resident at the first trial | at the end | growth | open fds (first, end) |")
print("|---|---|---|---|---|")
for n in ("plant", "actuate", "track", "run"):
    if ("start", n) not in samples or ("end", n) not in samples:
        if n != "run": fail.append("no memory samples of %s" % n)
        continue
    (r0, f0), (r1, f1) = samples[("start", n)], samples[("end", n)]
    growth = (r1 - r0) / r0
    print("| %s | %d kB | %d kB | %+.2f %% | %d, %d |" % (n, r0, r1, 100 * growth, f0, f1))
    # The run keeps its experiment's trials in memory: reported, not judged.
    if n != "run" and growth >= 0.01: fail.append("%s grew by %.2f %%" % (n, 100 * growth))
    if n != "run" and f1 > f0: fail.append("%s holds %d descriptors, %d after the first trial" % (n, f1, f0))
def line_of(node, pattern):
    m = re.findall(r"^\[%s\] .*%s.*$" % (node, pattern), log, re.M)
    return m[-1] if m else ""
tick = re.search(r"(\d+) ticks, p50 (\d+) us, p99 (\d+) us, max (\d+) us", line_of("actuate", "tick lateness"))
phys = re.search(r"(\d+) ticks, p50 (\d+) us, p99 (\d+) us, max (\d+) us", line_of("plant", "physics tick lateness"))
track = line_of("track", "frames from")
frames = re.search(r"(\d+) frames from", track)
missing = re.search(r"(\d+) frame numbers missing", track)
print()
if tick:
    print("actuate command ticks: %s, p50 %s us, p99 %s us, max %s us" % tick.groups())
    if int(tick.group(4)) >= 150000: fail.append("a command tick was %s us late (watchdog 150 ms)" % tick.group(4))
else:
    fail.append("no tick lateness from actuate")
if phys: print("plant physics ticks:   %s, p50 %s us, p99 %s us, max %s us" % phys.groups())
if frames:
    got, lost = int(frames.group(1)), int(missing.group(1)) if missing else 0
    print("camera frames: %d tracked, %d never reached the tracker (%.2f %%)" % (got, lost, 100 * lost / max(1, got + lost)))
else:
    fail.append("no frame count from the tracker")
runs = [l.split() for l in open(d + "/trials.txt")]
print("experiments: %d, trials %d, valid %d (the last one stopped by the soak's Ctrl-C)" % (
    len(runs), sum(int(r[2]) for r in runs), sum(int(r[3]) for r in runs)))
print("\n".join("FAIL: " + f for f in fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
