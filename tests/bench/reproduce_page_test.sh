#!/usr/bin/env bash
# `swimbench reproduce` writes reproduce.html beside its figures: the table and every figure as an
# interactive chart, which headless Chromium must draw with the marks each figure's data calls
# for, with a quiet console (report_charts_check.py). Usage: reproduce_page_test.sh SWIMBENCH
set -euo pipefail
swimbench=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$swimbench" reproduce --quick --re low --out "$dir/out" > "$dir/reproduce.out"
[ -s "$dir/out/reproduce.html" ] || { echo "FAIL: no reproduce.html"; exit 1; }
rows=$(grep -c '^<tr><td class="l">low</td>' "$dir/out/reproduce.html")
[ "$rows" -eq 5 ] || { echo "FAIL: $rows table rows, expected 5"; exit 1; }
python3 "$(dirname "$0")/report_charts_check.py" "$dir/out/reproduce.html" "$dir/out"
