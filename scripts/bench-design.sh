#!/usr/bin/env bash
# The next build, checked the way a lab would check it in the tank: for each elastic plant, the
# built robot's closed loop (TRIALS trials from the model's optimum, on the tank's calibrated
# camera, as scripts/bench-closed-loop.sh runs it), then `swimbench design` on that experiment
# for K actuators, then the proposed robot (the same body, water and camera, the new actuators:
# the design's plant.yaml) in its own closed loop of TRIALS trials from the design's gait.
# Prints one row per plant and K: the built robot's best, the design's prediction with its
# jackknife spread, the proposed robot's open loop and best, and best over built best.
#   [OBJECTIVE=geometric|energy] [KS="+0 +2"] scripts/bench-design.sh [BUILD_DIR=build/release] [TRIALS=20] [PLANTS...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
trials=${2:-20}
objective=${OBJECTIVE:-geometric}
ks=${KS:-"+0 +2"}  # actuator counts of the next build, relative to the built robot's
shift $(( $# > 2 ? 2 : $# ))
plants=("$@")
[ ${#plants[@]} -gt 0 ] || plants=(elastic-plant elastic-plant-high-re elastic-four-segments elastic-tapered
                                    elastic-stiff-pair elastic-soft-triple)
dir=$(mktemp -d)
if [ -n "${KEEP:-}" ]; then echo "experiments kept in $dir" >&2; else trap 'rm -rf "$dir"' EXIT; fi
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); v=d$2; print('-' if v is None else ('%.4g' % v if isinstance(v, float) else v))" "$1"; }
experiment() {  # plant actuate gait settle calibration out
  cat > "$6.yaml" <<YAML
plant: $1
actuate: $2
calibration: $5
gait: $3
period_s: 1.0
trials: $trials
measure_cycles: 3
settle_cycles: $4
identify: true
grade: false
objective: $objective
YAML
  "$build/swimbench" run "$6.yaml" --out "$6" > "$6.log" 2>&1 || true
}
echo "objective: $objective, $trials trials each"
echo "| plant | built: actuators, best | next build: actuators | predicted | proposed: open loop | proposed: best | best / built best | wall time |"
echo "|---|---|---|---|---|---|---|---|"
for plant in "${plants[@]}"; do
  gait=two_mode_low_re.json settle=1
  grep -q "re: high" "examples/$plant.yaml" && gait=serpenoid_high_re_a6.5.json settle=3
  cal=$(scripts/calibrate-plant-camera.sh "$build" "examples/$plant.yaml" "$dir/$plant-views")
  built="$dir/$plant-built"
  experiment "$PWD/examples/$plant.yaml" "$PWD/examples/$plant-actuate.yaml" "$PWD/examples/$gait" $settle "$cal" "$built"
  m=$(grep -E "^\s+count:" "examples/$plant-actuate.yaml" | head -1 | awk '{print $2}')
  built_best=$(field "$built/summary.json" "['best_efficiency']")
  for dk in $ks; do
    k=$((m + dk)) next="$dir/$plant-next$k" start=$(date +%s.%N)
    if ! "$build/swimbench" design "$built" --actuators $k --out "$next" > "$next.log" 2>&1; then
      echo "| $plant | $m, $built_best | $k | (no design: $(tail -1 "$next.log" | cut -c1-120)) | | | | |"
      continue
    fi
    experiment "$next/plant.yaml" "$next/actuate.yaml" "$next/gait.json" $settle "$cal" "$next-run"
    end=$(date +%s.%N)
    predicted="$(field "$next/design.json" "['predicted']['efficiency']") +- $(field "$next/design.json" "['predicted_efficiency_spread']")"
    python3 - "$plant" "$m" "$built_best" "$k" "$predicted" "$next-run/summary.json" "$start" "$end" <<'PY'
import json, sys
plant, m, built, k, predicted, path, a, b = sys.argv[1:]
try:
    s = json.load(open(path))
except (OSError, ValueError):
    print("| %s | %s, %s | %s | %s | (no summary) | | | |" % (plant, m, built, k, predicted)); sys.exit()
ol, best = s.get("open_loop_efficiency"), s.get("best_efficiency")
ratio = "%.3f" % (best / float(built)) if best is not None and built != "-" else "-"
f = lambda v: "-" if v is None else "%.4g" % v
print("| %s | %s, %s | %s | %s | %s | %s | %s | %.0f s |" % (plant, m, built, k, predicted, f(ol), f(best), ratio, float(b) - float(a)))
PY
  done
done
