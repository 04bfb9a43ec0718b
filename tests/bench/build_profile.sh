#!/usr/bin/env bash
# Build-time profile: configures and builds a tree from scratch as README's quick start does (Ninja, Release)
# with the compiler cache off, timing every compile and link step's CPU time through compile_timer.sh, then
# prints the slowest steps, the CPU per area and the totals. docs/performance.md keeps its tables.
#
#   tests/bench/build_profile.sh [--source DIR] [--build DIR] [--top N] [--jobs J] [--target T]... [--then-all]
#                                [-- cmake -D options ...]
#
# --target builds only those targets (README's build is `--target vsing`, what the release build preset
# builds); --then-all then builds the rest of the tree and profiles the whole, as the test command would.
# DIR defaults: this checkout, and a fresh build/profile under it (removed first). Any checkout can be profiled
# (an older commit's worktree, say), so before and after are measured by the same script in the same session.
# CPU seconds are the measure to compare: wall time depends on the machine's other load, CPU time hardly.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
build=""
top=25
jobs=2
targets=()
then_all=0
while [ $# -gt 0 ]; do
  case "$1" in
    --source) src="$(cd "$2" && pwd)"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --top) top="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --target) targets+=("$2"); shift 2 ;;
    --then-all) then_all=1; shift ;;
    --) shift; break ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "build_profile.sh: unknown argument '$1' (expected --source, --build, --top, --jobs or -- cmake options)" >&2; exit 2 ;;
  esac
done
case "$top" in ''|*[!0-9]*) echo "build_profile.sh: --top expects a count, found '$top'" >&2; exit 2 ;; esac
case "$jobs" in ''|*[!0-9]*|0) echo "build_profile.sh: --jobs expects a count >= 1, found '$jobs'" >&2; exit 2 ;; esac
[ -n "$build" ] || build="$src/build/profile"
rm -rf "$build"
mkdir -p "$build"
log="$build/compile_times.txt"
: > "$log"
export CCACHE_DISABLE=1 VSING_COMPILE_LOG="$log"
t0=$(date +%s.%N)
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$here/compile_timer.sh" -DCMAKE_CXX_LINKER_LAUNCHER="$here/compile_timer.sh" \
  "$@" > "$build/configure.log"
t1=$(date +%s.%N)
# report LABEL WALL_SECONDS: the profile of every step logged so far.
report() {
  awk -v top="$top" -v root="$build/" -v label="$1" -v wall="$2" -v tconf="$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')" -v jobs="$jobs" '
  { cpu = $1; f = $3; sub("^" root, "", f); n++;
    link = (f !~ /\.o$/ && f !~ /\.gch$/ && f !~ /\.pch$/);
    if (link) { lcpu += cpu; nl++ } else { ccpu += cpu; nc++ }
    area = f; sub("/CMakeFiles/.*", "", area); if (link) area = "(links)";
    acpu[area] += cpu; an[area]++;
    line[n] = sprintf("%8.1f %8.1f  %s", cpu, $2, f); key[n] = cpu }
  END {
    printf "== %s\n", label
    printf "slowest %d steps (CPU s, wall s, output):\n", top
    for (k = 1; k <= top && k <= n; k++) { b = 0; for (i = 1; i <= n; i++) if (!(i in used) && (b == 0 || key[i] > key[b])) b = i; used[b] = 1; print line[b] }
    printf "\nCPU by area (s, steps):\n"
    for (a in acpu) printf "%8.1f %5d  %s\n", acpu[a], an[a], a | "sort -rn"
    close("sort -rn")
    printf "\nconfigure: %.1f s wall\n", tconf
    printf "build: %.1f s wall with %d jobs; %d compile steps %.1f CPU s, %d link steps %.1f CPU s, total %.1f CPU s\n\n", wall, jobs, nc, ccpu, nl, lcpu, ccpu + lcpu
  }' "$log"
}
: > "$log"  # configure's try-compiles are not the build
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build" -j "$jobs" --target "${targets[@]}" > "$build/build.log"
  t2=$(date +%s.%N)
  report "targets: ${targets[*]}" "$(awk -v a="$t1" -v b="$t2" 'BEGIN{print b-a}')" | tee "$build/profile.txt"
  [ "$then_all" = 1 ] || exit 0
fi
cmake --build "$build" -j "$jobs" >> "$build/build.log"
t3=$(date +%s.%N)
report "the whole tree" "$(awk -v a="$t1" -v b="$t3" 'BEGIN{print b-a}')" | tee -a "$build/profile.txt"
