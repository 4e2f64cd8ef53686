#!/usr/bin/env bash
# Builds the optimizer's libFuzzer targets with clang (ASan + UBSan) against its sources and runs
# each for a bounded time, seeded with the shipped gait files and the malformed fixtures. Fails on
# any crash, sanitizer report, unnamed exception or input that runs past the time-out.
# Usage: run_fuzzers.sh SOURCE_DIR SECONDS BUILD_DIR
set -euo pipefail
src=$1
seconds=${2:-20}
out=$3
if ! command -v clang++ >/dev/null; then
  echo "fuzzers cannot run: clang++ missing (package clang)"; exit 1
fi
mkdir -p "$out"
# ccache keyed on paths relative to the sources, so that a fresh clone elsewhere hits the cache
# of an earlier one (the objects are the fuzzers' own; their debug paths matter little).
launcher=()
if command -v ccache >/dev/null; then
  launcher=(ccache)
  export CCACHE_BASEDIR="$src" CCACHE_NOHASHDIR=1
fi
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$src/optimizer/include" -isystem /usr/include/eigen3)
# What the reader and the evaluation need, and no more (the search and its gradients are not
# reached from a gait file).
lib_sources=(cost cubic_spline displacement evaluation gait gait_file shape_mode swimmer_model)
objs=()
for name in "${lib_sources[@]}"; do
  s="$src/optimizer/src/$name.cpp"
  o="$out/$name.o"
  if [ ! -f "$o" ] || [ "$s" -nt "$o" ]; then
    "${launcher[@]}" clang++ "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" -c "$s" -o "$o"
  fi
  objs+=("$o")
done
status=0
for target in fuzz_gait_evaluate; do
  clang++ "${flags[@]}" "$src/tests/optimizer/fuzz/$target.cpp" "${objs[@]}" -o "$out/$target"
  mkdir -p "$out/corpus-$target"
  echo "== $target: ${seconds} s"
  if ! "$out/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
       -print_final_stats=1 -artifact_prefix="$out/$target-" \
       "$out/corpus-$target" "$src/examples" "$src/tests/data/malformed" "$src/tests/data/refused" \
       2>"$out/$target.log"; then
    tail -40 "$out/$target.log"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov: " "$out/$target.log" | tail -3 || true
done
exit $status
