#!/usr/bin/env bash
# The closed loop's targets on the elastic plants, in one process (simulated time): for each plant
# and objective, a 20-trial experiment from the model's optimum (two-mode at low Re, serpenoid at
# high Re), graded against the plant simulation's own optimum under the same objective. Prints
# one table row per case: the open-loop fraction of the plant optimum, the trials to 95 % of it,
# the final fraction, whether the grade held, and the wall time. Each plant's camera is first
# calibrated the tank's way (`calibrate views`, then `calibrate intrinsics` and `calibrate tank`),
# and the lab's model of the robot is the plant's -actuate.yaml, never the plant file.
#   [REFINER=bobyqa|bayes|cobyla] [HARMONICS="3"] [OBJECTIVES="geometric energy"] [KEEP=1]
#     scripts/bench-closed-loop.sh [BUILD_DIR=build/release] [TRIALS=20] [PLANTS...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
trials=${2:-20}
refiner=${REFINER:-}  # empty: the experiment's default (bobyqa under geometric, bayes under energy)
shift $(( $# > 2 ? 2 : $# ))
plants=("$@")
[ ${#plants[@]} -gt 0 ] || plants=(elastic-plant elastic-plant-high-re elastic-four-segments elastic-tapered
                                    elastic-stiff-pair elastic-soft-triple)
dir=$(mktemp -d)
# KEEP=1 keeps every case's experiment directory (its trial store) for a look afterwards.
if [ -n "${KEEP:-}" ]; then echo "experiments kept in $dir" >&2; else trap 'rm -rf "$dir"' EXIT; fi
echo "measured steps: ${refiner:-the default for each objective}${HARMONICS:+, harmonics $HARMONICS}"
echo "| plant | objective | open loop / optimum | trials to 95 % | final / optimum | grade (tolerance) | valid trials | wall time |"
echo "|---|---|---|---|---|---|---|---|"
for plant in "${plants[@]}"; do
  gait=two_mode_low_re.json settle=1
  # At high Re the body coasts: three cycles at full amplitude before measuring.
  grep -q "re: high" "examples/$plant.yaml" && gait=serpenoid_high_re_a6.5.json settle=3
  cal=$(scripts/calibrate-plant-camera.sh "$build" "examples/$plant.yaml" "$dir/$plant-views")
  for objective in ${OBJECTIVES:-geometric energy}; do
    cat > "$dir/$plant-$objective.yaml" <<YAML
plant: $PWD/examples/$plant.yaml
actuate: $PWD/examples/$plant-actuate.yaml
calibration: $cal
gait: $PWD/examples/$gait
period_s: 1.0
trials: $trials
measure_cycles: 3
settle_cycles: $settle
identify: true
grade: true
objective: $objective
YAML
    [ -z "$refiner" ] || echo "refiner: $refiner" >> "$dir/$plant-$objective.yaml"
    # HARMONICS: the harmonic orders the measured steps search too (refine_harmonics).
    [ -z "${HARMONICS:-}" ] || echo "refine_harmonics: [${HARMONICS// /, }]" >> "$dir/$plant-$objective.yaml"
    start=$(date +%s.%N)
    "$build/swimbench" run "$dir/$plant-$objective.yaml" --out "$dir/$plant-$objective" > /dev/null 2>&1 || true
    end=$(date +%s.%N)
    python3 - "$dir/$plant-$objective/summary.json" "$plant" "$objective" "$start" "$end" <<'PY'
import json, sys
path, plant, objective, a, b = sys.argv[1:]
try:
    s = json.load(open(path))
except (OSError, ValueError):
    print("| %s | %s | (no summary) | | | | | |" % (plant, objective)); sys.exit()
opt, ol, best = s.get("plant_optimum_efficiency"), s.get("open_loop_efficiency"), s.get("best_efficiency")
frac = lambda v: "%.3f" % (v / opt) if v is not None and opt else "-"
t95 = s.get("trials_to_95_percent_of_plant_optimum", -1)
g = s.get("grade", {})
grade = ("ok" if g.get("passed") else "FAILED") + (" (%.3f)" % g["tolerance"] if "tolerance" in g else "")
print("| %s | %s | %s | %s | %s | %s | %d of %d | %.0f s |" % (plant, objective, frac(ol), t95 if t95 > 0 else "not reached",
      frac(best), grade, s.get("valid_trials", 0), s.get("trials", 0), float(b) - float(a)))
PY
  done
done
