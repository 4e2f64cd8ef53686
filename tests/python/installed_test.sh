#!/usr/bin/env bash
# `cmake --install` of the Python component into a scratch prefix; the module then imports from
# the prefix's dist-packages (and not from the build tree) and evaluates an example.
set -euo pipefail
build=$1 python=$2 examples=$3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" --component python > /dev/null
site=$(find "$prefix" -name 'swimbench*.so' -printf '%h\n' | head -1)
[ -n "$site" ] || { echo "FAIL: nothing installed under $prefix"; exit 1; }
case "$site" in */dist-packages) ;; *) echo "FAIL: installed to $site, not a dist-packages"; exit 1;; esac
cd "$prefix"
PYTHONPATH="$site" "$python" - "$site" "$examples" <<'PY'
import os, sys
import swimbench
site, examples = sys.argv[1:]
assert os.path.dirname(swimbench.__file__) == site, swimbench.__file__
e = swimbench.evaluate(os.path.join(examples, "serpenoid_low_re_a6.5.json"))
# conventions.md's anchor for this gait: efficiency 0.253 within 0.5 % at N = 100.
assert abs(e["efficiency"] - 0.253) < 0.005 * 0.253, e
print("PASS: installed module at", site, "efficiency", e["efficiency"])
PY
