#!/usr/bin/env bash
# swimbench loads no image I/O (OpenCV's codecs, video and window modules and what they bring),
# and hands the commands that need it to swimbench-imaging beside it, unchanged.
#   lean_command_line_test.sh SWIMBENCH SWIMBENCH_IMAGING
set -uo pipefail
sb=$1 imaging=$2
fail=0
heavy='libopencv_(imgcodecs|videoio|highgui)|libgdal|libQt5|libavcodec|libgst'
# ldd's output is read whole before grep sees it: `ldd | grep -q` under pipefail fails at random,
# when grep stops at the first match and ldd dies of SIGPIPE.
sb_libs=$(ldd "$sb") || { echo "FAIL: ldd $sb"; fail=1; }
imaging_libs=$(ldd "$imaging") || { echo "FAIL: ldd $imaging"; fail=1; }
if grep -E "$heavy" <<< "$sb_libs"; then echo "FAIL: swimbench loads the libraries above"; fail=1; fi
# The same pattern finds them in the helper: the check above can see what it looks for.
if ! grep -qE "$heavy" <<< "$imaging_libs"; then echo "FAIL: pattern finds nothing in $imaging"; fail=1; fi

help=$("$sb" --help)
for c in evaluate run actuate track render calibrate report reproduce demo; do
  grep -qE "^  $c " <<< "$help" || { echo "FAIL: swimbench --help does not list $c"; fail=1; }
done
out=$("$sb" track --help) || { echo "FAIL: track --help exit $?"; fail=1; }
grep -q "Usage: $sb track" <<< "$out" || { echo "FAIL: track's usage line: $(head -2 <<< "$out")"; fail=1; }
"$sb" render --no-such-option > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: a bad option to render is not exit 2"; fail=1; }
"$sb" report /nonexistent-experiment > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: report of a missing experiment is not exit 2"; fail=1; }

# Without its helper, an imaging command fails with the reason; the rest still runs.
lone=$(mktemp -d)
trap 'rm -rf "$lone"' EXIT
cp "$sb" "$lone/swimbench"
err=$("$lone/swimbench" track x 2>&1 > /dev/null)
rc=$?
[ $rc -eq 1 ] && grep -q "swimbench-imaging" <<< "$err" ||
  { echo "FAIL: no helper: exit $rc, '$err'"; fail=1; }
"$lone/swimbench" evaluate --help > /dev/null || { echo "FAIL: evaluate without the helper"; fail=1; }
[ $fail -eq 0 ] && echo "lean command line: ok"
exit $fail
