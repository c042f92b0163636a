#!/bin/bash
# The breathing-mode resonances of Cases I and II (doc/resonance.md): the
# step responses of prm/resonance-case-{I,II}-{stress-free,compressed}.prm,
# ε = 0 → 0.1 on the stress-free shape (f_sf) and ε = 0.8 → 0.9 (Case I) or
# 0.6 → 0.7 (Case II) from the compressed static shape (f_c), six periods
# each at 1 MHz. Builds mbshell if needed, runs the four cases in WORK
# (default a temporary folder), two at a time, and copies each run's
# resonance.csv, spectrum.csv, timeseries.csv and parameters.prm into
# results/<case>/ beside this file. About 200 s a run on one core.
# Usage: studies/resonance/run.sh [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../contrib/studies/study_setup.sh"
cases=(case-I-stress-free case-I-compressed case-II-stress-free case-II-compressed)
run_case() {
  sed "s#^\( *set Directory *=\).*#\1 $1#" "$root/prm/resonance-$1.prm" > "$work/$1.prm"
  (cd "$work" && OMP_NUM_THREADS=1 "$root/build/mbshell-dynamics" "$1.prm" > "$1.log")
}
for i in 0 2; do
  run_case "${cases[$i]}" & run_case "${cases[$((i + 1))]}"; wait
done
for c in "${cases[@]}"; do
  out="$here/results/$c"
  rm -rf "$out"; mkdir -p "$out"
  cp "$work/$c"/{parameters.prm,resonance.csv,spectrum.csv,timeseries.csv} "$out/"
  echo "$out: $(tail -n 1 "$out/resonance.csv" | cut -d, -f1-5)"
done
