#!/usr/bin/env bash
# The sanitizer stage of CI (docs/fuzzing.md), in one clang build folder
# (build-fuzz) where every library has ASan, UBSan and libFuzzer coverage:
#   1. builds the fuzz targets and the io, sim and platform tests;
#   2. replays every seed (fuzz/corpus/<target>/) and every past crash
#      (fuzz/crashes/<target>/): any crash fails;
#   3. fuzzes each target for FUZZ_SECONDS (default 20), two at a time: a
#      new crash fails, and its input is kept for fuzz/crashes/;
#   4. runs the io, sim and platform tests on the sanitized build.
# Environment: FUZZ_SECONDS (0: replay only), FUZZ_BUILD_DIR (build-fuzz),
# FUZZ_NO_BUILD=1 to use what the folder holds (no tests then),
# FUZZ_HDF5=1 to fuzz the HDF5 reader too (replayed always: libhdf5 itself
# over-reads on mutated files, docs/fuzzing.md), SANITIZED_TESTS (a regex
# of the test executables to build and run, by their ctest label; default:
# all of io and sim and a few platform tests, see below; empty: none).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-20}
build=${FUZZ_BUILD_DIR:-build-fuzz}
# Under ASan + UBSan + coverage a camera run costs ~19x its Release CPU time
# (demo01: 13.3 s vs 0.7 s), so of the platform tests only these run here
# (interrupt_test is left out: it signals edflow-vp 700 ms after start,
# before a sanitized binary has set its handler).
platform_subset='platform_(dvs_full_check|stream_generator|replay_plain_path)_test'
tests=${SANITIZED_TESTS-^((io|sim)_.*test.*|$platform_subset)\$}
jobs=$(nproc)
log() { printf '[fuzz/run.sh %s] %s\n' "$(date +%T)" "$*"; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
symbolizer=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer

test_targets=()
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  log "configure and build $build (clang, ASan + UBSan + libFuzzer coverage)"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$build" -DEDFLOW_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" "${launcher[@]}" >/dev/null
  if [ -n "$tests" ]; then
    mapfile -t test_targets < <(cmake --build "$build" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p' |
                                grep -E "$tests" || true)
  fi
  # One target per invocation: several in one make run race on the targets
  # they share (two links of one executable: "Text file busy").
  for target in edflow_fuzzers "${test_targets[@]}"; do cmake --build "$build" -j"$jobs" --target "$target"; done
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export TMPDIR=$work  # the fuzz targets' input files
mapfile -t targets < <(find "$build/fuzz" -maxdepth 1 -type f -name 'fuzz_*' -perm -u+x -printf '%f\n' | sort)
[ ${#targets[@]} -gt 0 ] || { echo "no fuzz targets in $build/fuzz" >&2; exit 1; }

failed=()
found=$build/fuzz-found  # inputs that crashed, kept after this script
log "replay: every seed and every past crash of ${#targets[@]} targets"
for t in "${targets[@]}"; do
  dirs=()
  for d in fuzz/corpus/$t fuzz/crashes/$t; do [ -d "$d" ] && dirs+=("$d"); done
  [ ${#dirs[@]} -gt 0 ] || { echo "  $t: no corpus (fuzz/corpus/$t)" >&2; failed+=("$t:replay"); continue; }
  files=$(find "${dirs[@]}" -type f | wc -l)
  if "$build/fuzz/$t" -runs=0 -timeout=10 "${dirs[@]}" >"$work/$t.replay.log" 2>&1; then
    echo "  $t: $files files, clean"
  else
    echo "  $t: CRASH on replay ($files files in ${dirs[*]})" >&2
    grep -A60 -m1 'ERROR\|broken promise\|terminate called\|runtime error\|Running: ' "$work/$t.replay.log" >&2 ||
      tail -n 60 "$work/$t.replay.log" >&2
    failed+=("$t:replay")
  fi
done

fuzz_one() {  # target: fuzzes into a scratch copy of its corpus; rc in $work/<target>/rc
  local t=$1 out=$work/$1 rc=0
  mkdir -p "$out/corpus" "$found/$t"
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$found/$t/" "$out/corpus" "fuzz/corpus/$t" >"$out/log" 2>&1 || rc=$?
  echo "$rc" >"$out/rc"
}
if [ "$seconds" -gt 0 ]; then
  log "fuzz: $seconds s per target, $jobs at a time"
  fuzzed=()
  for t in "${targets[@]}"; do
    if [ "$t" = fuzz_reader_hdf5 ] && [ "${FUZZ_HDF5:-0}" != 1 ]; then continue; fi
    [ "$(jobs -rp | wc -l)" -ge "$jobs" ] && wait -n
    fuzz_one "$t" &
    fuzzed+=("$t")
  done
  wait
  for t in "${fuzzed[@]}"; do
    if [ "$(cat "$work/$t/rc")" = 0 ]; then
      echo "  $t: $(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t/log") runs, clean"
    else
      echo "  $t: CRASH while fuzzing; the input, for fuzz/crashes/$t/:" >&2
      find "$found/$t" -type f | sed 's/^/    /' >&2
      grep -A60 -m1 'ERROR\|broken promise\|terminate called\|runtime error' "$work/$t/log" >&2 ||
        tail -n 60 "$work/$t/log" >&2
      failed+=("$t:fuzz")
    fi
  done
fi

if [ ${#test_targets[@]} -gt 0 ]; then
  log "tests on the sanitized build: ${#test_targets[@]} executables matching '$tests'"
  # Only the executables built above have their tests discovered; the rest
  # are placeholders named *_NOT_BUILT. Left out (docs/fuzzing.md):
  # libhdf5 1.10.8's own over-read inside H5Dread on corrupt chunks.
  known='^Hdf5Hostile\.EveryCorruptByteIsAnErrorOrHarmless$'
  ctest --test-dir "$build" -L '^(io|sim|platform)$' -E "_NOT_BUILT\$|$known" --output-on-failure -j"$jobs" \
    --no-tests=error || failed+=("ctest")
fi

if [ ${#failed[@]} -gt 0 ]; then
  log "FAILED: ${failed[*]}"
  exit 1
fi
log "all clean"
