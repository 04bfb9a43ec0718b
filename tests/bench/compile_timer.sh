#!/usr/bin/env bash
# Compiler launcher for build_profile.sh: runs one compile or link command and appends its CPU time (user +
# system, seconds), wall time and output file to $VSING_COMPILE_LOG. CPU time, not wall time, is the measure:
# on a shared machine a step's wall time grows with the load, its CPU time hardly does.
set -u
out="?"
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && out="$a"
  prev="$a"
done
tf=$(mktemp)
/usr/bin/time -f '%U %S %e' -o "$tf" "$@"
rc=$?
if [ -n "${VSING_COMPILE_LOG:-}" ] && [ -s "$tf" ]; then
  read -r u s e < <(tail -1 "$tf")
  # One line per step, written with a single append (atomic for lines this short under parallel jobs).
  printf '%s %s %s\n' "$(awk -v u="$u" -v s="$s" 'BEGIN{printf "%.2f", u+s}')" "$e" "$out" >> "$VSING_COMPILE_LOG"
fi
rm -f "$tf"
exit $rc
