#!/usr/bin/env bash
# The soak: the simulated set (`swimbench launch`: plant, actuate, track) and closed-loop
# experiments over LCM (`swimbench run --nodes sim`, one after another) for MINUTES, in a private
# network namespace, with a CPU hog sharing the core that the plant and the tracker are pinned to.
# It prints, per node, resident and anonymous memory (the lowest of the samples taken every 2 s in the first
# and in the last quarter of the time after the first trial: the floor, which a leak raises and
# the frames a node holds for a moment do not) and open descriptors,
# the camera frames the tracker never got, the actuate node's command tick lateness and the
# plant's physics tick lateness (p50, p99, max), and the trials run. It fails when a node dies, a
# node's resident and anonymous memory (their floors as above) both grow by more than 1 % and
# more than they swung in the first quarter (a leak raises both), a node's descriptors grow, or
# a command tick is ever later than the controller's 150 ms watchdog.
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

sample() {  # SECONDS: one line per process: seconds name rss_kB fds anon_kB
  local n p
  for n in plant actuate track run; do
    p=${pid[$n]:-}
    [ -n "$p" ] && [ -d "/proc/$p" ] || continue
    echo "$1 $n $(awk '/^VmRSS/ {print $2}' "/proc/$p/status") $(ls "/proc/$p/fd" | wc -l)" \
      "$(awk '/^RssAnon/ {print $2}' "/proc/$p/status")"
  done >> "$dir/samples.txt"
}

end=$((SECONDS + minutes * 60))
experiments=0 sampling=0 next_sample=0
: > "$dir/trials.txt"
while [ "$SECONDS" -lt "$end" ]; do
  experiments=$((experiments + 1))
  out=$dir/exp$experiments
  "$swimbench" run "$dir/experiment.yaml" --out "$out" --nodes sim > "$out.out" 2> "$out.err" &
  pid[run]=$!
  while kill -0 "${pid[run]}" 2>/dev/null && [ "$SECONDS" -lt "$end" ]; do
    # Every 2 s from the first trial on (a node's first moments are its start-up, not growth).
    [ "$sampling" = 0 ] && [ "$(trials_in "$out")" -ge 1 ] && sampling=1
    if [ "$sampling" = 1 ] && [ "$SECONDS" -ge "$next_sample" ]; then
      sample "$SECONDS"
      next_sample=$((SECONDS + 2))
    fi
    sleep 1
  done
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
# Growth: the lowest resident size in the last quarter of the sampled time against the lowest in
# the first. The nodes hand their free heap pages back each second (resident_bytes), so a sample
# is what a node holds then, and that includes the camera frames queued at that moment (up to
# a few hundred kB each, more of them when the hog has the core): the floor leaves those out,
# and a leak, which raises every later sample, still raises it.
samples = {}
for line in open(d + "/samples.txt"):
    t, name, rss, fds, anon = line.split()
    samples.setdefault(name, []).append((int(t), int(rss), int(fds), int(anon)))
print("soak of %s minutes, CPU hog on the plant's and the tracker's core\n" % minutes)
print("| process | resident, first quarter (floor) | last quarter (floor) | growth | anonymous, first quarter (floor) | last quarter (floor) | growth | open fds (first, last) |")
print("|---|---|---|---|---|---|---|---|")
for n in ("plant", "actuate", "track", "run"):
    got = samples.get(n, [])
    if len(got) < 2:
        if n != "run": fail.append("too few memory samples of %s" % n)
        continue
    t0, t1 = got[0][0], got[-1][0]
    quarter = max(5, (t1 - t0) / 4)
    first = [g for g in got if g[0] <= t0 + quarter]
    last = [g for g in got if g[0] >= t1 - quarter]
    r0, r1 = min(g[1] for g in first), min(g[1] for g in last)
    a0, a1 = min(g[3] for g in first), min(g[3] for g in last)
    # How far the node's memory already swung within the first quarter: the floor is one
    # sample, and a frame more or less in flight at that moment moves it by as much.
    r_swing = max(g[1] for g in first) - r0
    a_swing = max(g[3] for g in first) - a0
    f0, f1 = got[0][2], got[-1][2]
    growth, anon_growth = (r1 - r0) / r0, (a1 - a0) / max(a0, 1)
    print("| %s | %d kB | %d kB | %+.2f %% | %d kB | %d kB | %+.2f %% | %d, %d |" %
          (n, r0, r1, 100 * growth, a0, a1, 100 * anon_growth, f0, f1))
    # A leak is anonymous memory (heap, stacks), and it raises the resident size with it. Either
    # alone moves for other reasons: the resident size's file pages (the libraries' code) grow
    # as code first runs, when a later trial takes a path the first did not; the anonymous
    # floor moves with the heap's arenas for a while after start, and by a camera frame or two
    # (600 kB of the plant's 16 MB) with what is in flight when a sample is taken. Growth in
    # both, by more than 1 % and more than the first quarter's own swing, is a leak.
    # The run keeps its experiment's trials in memory, and each experiment is a new run:
    # reported, not judged.
    leaked = (r1 - r0 > max(0.01 * r0, r_swing)) and (a1 - a0 > max(0.01 * a0, a_swing))
    if n != "run" and leaked:
        fail.append("%s grew by %.2f %% (anonymous memory by %.2f %%)" %
                    (n, 100 * growth, 100 * anon_growth))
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
