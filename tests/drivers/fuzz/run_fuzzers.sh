#!/usr/bin/env bash
# Builds each libFuzzer target with clang (ASan + UBSan) against the drivers' sources and runs it
# for a bounded time. Fails on any crash or sanitizer report; says so if clang is missing.
set -euo pipefail
src=$1          # project source dir
seconds=${2:-20}
out=$3          # build dir for the fuzzers
if ! command -v clang++ >/dev/null; then
  echo "fuzzers cannot run: clang++ missing (package clang)"; exit 1
fi
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$src/drivers/include")
lib_sources=(actuator_client actuator_envelope actuator_protocol bus_error can_frame cannelloni
             frame_text node_controller)
objs=()
for s in "${lib_sources[@]}"; do
  o="$out/$s.o"
  if [ ! -f "$o" ] || [ "$src/drivers/src/$s.cpp" -nt "$o" ]; then
    clang++ "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" -c "$src/drivers/src/$s.cpp" -o "$o"
  fi
  objs+=("$o")
done
status=0
for target in fuzz_protocol fuzz_cannelloni fuzz_candump; do
  clang++ "${flags[@]}" "$src/tests/drivers/fuzz/$target.cpp" "${objs[@]}" -o "$out/$target"
  mkdir -p "$out/corpus-$target"
  echo "== $target: ${seconds} s"
  if ! "$out/$target" -max_total_time="$seconds" -rss_limit_mb=1024 -print_final_stats=1 \
       -artifact_prefix="$out/$target-" \
       "$out/corpus-$target" 2>"$out/$target.log"; then
    tail -40 "$out/$target.log"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/$target.log" || true
done
exit $status
