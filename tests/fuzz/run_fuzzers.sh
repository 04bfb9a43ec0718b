#!/usr/bin/env bash
# Runs every libFuzzer target of build/fuzz for SECONDS seconds (default 30) from its committed seed corpus,
# with ASan + UBSan; prints executions per target; exits non-zero on the first finding (its input is saved
# as build/fuzz/findings/<target>/crash-*: add it to tests/fuzz/regressions/<target>/ with the fix).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${FUZZ_BUILD_DIR:-$here/../../build/fuzz/tests/fuzz}
seconds=${1:-30}
shift || true
targets=${*:-csv pose_csv scenario ply pcd trajectory report map_chunk}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in $targets; do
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
    echo "fuzz: $t: $execs executions in ${seconds} s, no finding"
  else
    echo "fuzz: $t: FINDING (inputs in $findings):"
    grep -E 'ERROR|SUMMARY|==[0-9]+==|terminate called|what\(\)' "$log" | head -20 || tail -30 "$log"
    status=1
  fi
  rm -rf "$work" "$log"
done
exit $status
