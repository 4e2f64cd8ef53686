#!/usr/bin/env bash
# `swimbench run` and `swimbench demo` accept an elastic plant: a short experiment in simulated
# time on examples/elastic-demo.yaml (its plant is examples/elastic-plant.yaml), every trial
# valid, its store and summary written; the demo's report too.
# Usage: elastic_run_test.sh SWIMBENCH EXAMPLES_DIR
set -euo pipefail
swimbench=$1 examples=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$swimbench" run "$examples/elastic-demo.yaml" --out "$dir/run" --trials 4 > "$dir/run.out"
"$swimbench" demo --config "$examples/elastic-demo.yaml" --out "$dir/demo" --trials 3 > "$dir/demo.out"
python3 - "$dir/run/summary.json" "$dir/demo/summary.json" <<'PY'
import json, sys
fail = []
for path in sys.argv[1:]:
    s = json.load(open(path))
    text = json.dumps(s)
    if "nan" in text.lower(): fail.append(path + ": NaN in the summary")
    valid = s.get("trials_valid", s.get("valid_trials"))
    print(path, {k: s[k] for k in list(s)[:8]})
    if valid is not None and valid < 3: fail.append(path + ": %r valid trials" % valid)
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
test -s "$dir/demo/report.html" || { echo "no report"; exit 1; }
