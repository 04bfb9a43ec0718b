#!/usr/bin/env bash
# Runs every libFuzzer target of build/fuzz for SECONDS seconds (default 30) from its committed seed corpus,
# with ASan + UBSan; prints executions per target; exits non-zero on the first finding (its input is saved
# as build/fuzz/findings/<target>/crash-*: add it to tests/fuzz/regressions/<target>/ with the fix).
# VSING_FUZZ_JOBS=J runs J targets at a time (default 1; CI uses 2 on its two cores): each target still gets
# its SECONDS, and the lines are printed in the targets' order.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${FUZZ_BUILD_DIR:-$here/../../build/fuzz/tests/fuzz}
jobs=${VSING_FUZZ_JOBS:-1}
case "$jobs" in ''|*[!0-9]*|0) echo "run_fuzzers.sh: VSING_FUZZ_JOBS expects a count >= 1, found '$jobs'" >&2; exit 2 ;; esac
seconds=${1:-30}
shift || true
targets=${*:-csv pose_csv scenario ply pcd trajectory report map_chunk}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
results=$(mktemp -d)
# One target: fuzzes it, writes its report line(s) to $results/$t.out and its verdict to $results/$t.rc.
fuzz_one() {
  local t=$1 work findings log execs
  work=$(mktemp -d)
  cp -r "$here/corpus/$t/." "$work/"
  findings=$build/../../findings/$t
  mkdir -p "$findings"
  log=$work.log
  # -rss_limit_mb guards against a parser allocating on a header's word; -max_len covers every seed (the
  # very long lines of real files are unit tests: here short inputs explore more per second).
  if "$build/fuzz_$t" "$work" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 -timeout=10 \
      -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1; then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz: $t: $execs executions in ${seconds} s, no finding" > "$results/$t.out"
    echo 0 > "$results/$t.rc"
  else
    { echo "fuzz: $t: FINDING (inputs in $findings):"
      grep -E 'ERROR|SUMMARY|==[0-9]+==|terminate called|what\(\)' "$log" | head -20 || tail -30 "$log"; } > "$results/$t.out"
    echo 1 > "$results/$t.rc"
  fi
  rm -rf "$work" "$log"
}
running=0
for t in $targets; do
  if [ ! -x "$build/fuzz_$t" ]; then
    echo "run_fuzzers.sh: no fuzz target $build/fuzz_$t (build the fuzz or sanitize preset first)" >&2
    exit 2
  fi
done
for t in $targets; do
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
status=0
for t in $targets; do
  cat "$results/$t.out" 2>/dev/null || echo "fuzz: $t: no result (the fuzzing job died)"
  [ "$(cat "$results/$t.rc" 2>/dev/null || echo 1)" = 0 ] || status=1
done
rm -rf "$results"
exit $status
