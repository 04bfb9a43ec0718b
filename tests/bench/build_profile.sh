#!/usr/bin/env bash
# Build-time profile: configures and builds a tree from scratch as README's quick start does (Ninja, Release)
# with the compiler cache off, timing every compile and link step's CPU time through compile_timer.sh, then
# prints the slowest steps, the CPU per area and the totals. docs/performance.md keeps its tables.
#
#   tests/bench/build_profile.sh [--source DIR] [--build DIR] [--top N] [--jobs J] [-- cmake -D options ...]
#
# DIR defaults: this checkout, and a fresh build/profile under it (removed first). Any checkout can be profiled
# (an older commit's worktree, say), so before and after are measured by the same script in the same session.
# CPU seconds are the measure to compare: wall time depends on the machine's other load, CPU time hardly.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
build=""
top=25
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --source) src="$(cd "$2" && pwd)"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --top) top="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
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
: > "$log"  # configure's try-compiles are not the build
cmake --build "$build" -j "$jobs" > "$build/build.log"
t2=$(date +%s.%N)
awk -v top="$top" -v root="$build/" -v tc="$t0" -v t1="$t1" -v t2="$t2" -v jobs="$jobs" '
  { cpu = $1; wall = $2; f = $3; sub("^" root, "", f); n++;
    link = (f !~ /\.o$/ && f !~ /\.gch$/ && f !~ /\.pch$/);
    if (link) { lcpu += cpu; nl++ } else { ccpu += cpu; nc++ }
    area = f; sub("/CMakeFiles/.*", "", area); if (link) area = "link";
    acpu[area] += cpu; an[area]++;
    line[n] = sprintf("%8.1f %8.1f  %s", cpu, wall, f); key[n] = cpu }
  END {
    # the top N steps by CPU (selection, N is small)
    printf "slowest %d steps (CPU s, wall s, output):\n", top
    for (k = 1; k <= top && k <= n; k++) { b = 0; for (i = 1; i <= n; i++) if (!(i in used) && (b == 0 || key[i] > key[b])) b = i; used[b] = 1; print line[b] }
    printf "\nCPU by area (s, steps):\n"
    for (a in acpu) printf "%8.1f %5d  %s\n", acpu[a], an[a], a | "sort -rn"
    close("sort -rn")
    printf "\nconfigure: %.1f s wall\n", t1 - tc
    printf "build: %.1f s wall with %d jobs; %d compile steps %.1f CPU s, %d link steps %.1f CPU s, total %.1f CPU s\n", t2 - t1, jobs, nc, ccpu, nl, lcpu, ccpu + lcpu
  }' "$log" | tee "$build/profile.txt"
