#!/usr/bin/env bash
# Wall and CPU time of `vsing run` on the default scenario (every picture and report.html), against a
# baseline vsing measured in the same invocation, runs interleaved so both see the same machine load.
#
# usage: tests/bench/bench_run.sh VSING [BASELINE_VSING] [REPS]
#   BASELINE_ANALYSIS_DIR  analysis/ scripts matching the baseline binary (default: this tree's)
#   BENCH_ARGS             extra arguments for both runs (e.g. "--no-figures"; a baseline without the
#                          option fails, so use it without a baseline)
# Prints every run, then the median wall and CPU (user + sys of vsing and its children) per binary and
# the ratios. CPU time is the fairer comparison on a machine that other jobs load.
set -euo pipefail
new=${1:?usage: bench_run.sh VSING [BASELINE_VSING] [REPS]}
base=${2:-}
reps=${3:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export CI=1  # no progress bars

one() {  # label binary analysis_dir -> appends "label wall cpu" to $tmp/times
  local label=$1 bin=$2 adir=$3 out="$tmp/out-$1"
  rm -rf "$out"
  VSING_ANALYSIS_DIR=$adir /usr/bin/time -f "%e %U %S" -o "$tmp/t" "$bin" run -o "$out" ${BENCH_ARGS:-} >/dev/null 2>"$tmp/err" ||
    { echo "bench_run: $label failed:"; tail -5 "$tmp/err"; exit 1; }
  read -r wall user sys <"$tmp/t"
  local cpu
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {printf "%.2f", u + s}')
  echo "$label $wall $cpu" >>"$tmp/times"
  printf '%-9s wall %6.2f s   cpu %6.2f s   (%s)\n' "$label" "$wall" "$cpu" "$(ls "$out" | tr '\n' ' ' | cut -c1-60)"
}

for ((k = 0; k < reps; ++k)); do
  [[ -n $base ]] && one baseline "$base" "${BASELINE_ANALYSIS_DIR:-$here/analysis}"
  one new "$new" "$here/analysis"
done

median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
for label in baseline new; do
  grep -q "^$label " "$tmp/times" || continue
  w=$(awk -v l=$label '$1==l {print $2}' "$tmp/times" | median)
  c=$(awk -v l=$label '$1==l {print $3}' "$tmp/times" | median)
  echo "median $label: wall $w s, cpu $c s ($reps runs)"
  eval "${label}_w=$w ${label}_c=$c"
done
if [[ -n $base ]]; then
  awk -v bw="$baseline_w" -v nw="$new_w" -v bc="$baseline_c" -v nc="$new_c" 'BEGIN {printf "ratio baseline/new: wall %.2f, cpu %.2f\n", bw / nw, bc / nc}'
fi
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
