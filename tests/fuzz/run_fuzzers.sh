#!/usr/bin/env bash
# Builds a library's libFuzzer targets with clang (its own ASan + UBSan) against the library's
# sources and runs each for a bounded time, seeded with the files named in the library's list.
# Fails on any crash, sanitizer report, unnamed exception or input past the time-out, and prints
# what each run covered.
# Usage: run_fuzzers.sh LIST SECONDS OUT_DIR [INCLUDE_DIR...]
#   LIST: a bash file next to the targets (tests/<lib>/fuzz/fuzzers.list) that sets
#     sources  (paths from the project root), targets (file names next to LIST),
#     includes (from the project root), cflags (compile flags, optional), libs (link flags),
#     seeds (from the project root), and max_len.
set -euo pipefail
list=$(realpath "$1")
seconds=${2:-20}
out=$3
shift 3
here=$(dirname "$list")
src=$(realpath "$(dirname "$0")/../..")
if ! command -v clang++ >/dev/null; then
  echo "fuzzers cannot run: clang++ missing (package clang)"; exit 1
fi
sources=() targets=() includes=() cflags=() libs=() seeds=() max_len=8192 only=()
# shellcheck source=/dev/null
source "$list"
# FUZZ_ONLY="fuzz_a fuzz_b" runs just those (a long run of one target).
if [ -n "${FUZZ_ONLY:-}" ]; then read -r -a only <<<"$FUZZ_ONLY"; fi
mkdir -p "$out"
# ccache keyed on paths relative to the sources, so that a fresh clone elsewhere hits the cache
# of an earlier one (the objects are the fuzzers' own; their debug paths matter little).
launcher=()
if command -v ccache >/dev/null; then
  launcher=(ccache)
  export CCACHE_BASEDIR="$src" CCACHE_NOHASHDIR=1
fi
flags=(-std=c++20 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -isystem /usr/include/eigen3 -isystem /usr/include/opencv4)
for d in "${includes[@]}"; do flags+=(-I"$src/$d"); done
flags+=("${cflags[@]}")
for d in "$@"; do flags+=(-I"$d"); done
objs=()
for s in "${sources[@]}"; do
  o="$out/obj/${s//\//_}.o"
  mkdir -p "$out/obj"
  if [ ! -f "$o" ] || [ "$src/$s" -nt "$o" ]; then
    "${launcher[@]}" clang++ "${flags[@]}" -fsanitize=fuzzer-no-link -c "$src/$s" -o "$o"
  fi
  objs+=("$o")
done
# One archive: a target links only the members its code reaches.
rm -f "$out/libfuzzed.a"
ar rcs "$out/libfuzzed.a" "${objs[@]}"
seed_dirs=()
for d in "${seeds[@]}"; do seed_dirs+=("$src/$d"); done
status=0
for t in "${targets[@]}"; do
  target=${t%.cpp}
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " == *" $target "* ]]; then continue; fi
  "${launcher[@]}" clang++ "${flags[@]}" -fsanitize=fuzzer -c "$here/$t" -o "$out/obj/$target.o"
  clang++ "${flags[@]}" -fsanitize=fuzzer "$out/obj/$target.o" "$out/libfuzzed.a" "${libs[@]}" \
    -o "$out/$target"
  mkdir -p "$out/corpus-$target"
  echo "== $target: ${seconds} s"
  if ! "$out/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$out/$target-" \
       "$out/corpus-$target" "${seed_dirs[@]}" 2>"$out/$target.log"; then
    tail -40 "$out/$target.log"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov: " "$out/$target.log" | tail -3 || true
done
exit $status
