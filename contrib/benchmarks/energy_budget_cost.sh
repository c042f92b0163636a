#!/bin/bash
# What the energy budget (energy.csv) costs a run (not a test): Case II
# through contact at 1.0 MHz (prm/dynamics-case-II-1.0MHz-contact.prm), the
# first PERIODS periods (default 2), with every postprocessor and with all
# but the energy budget, interleaved, best of three, pinned to CORE (default
# 1) with one BLAS thread. Prints a markdown table: the wall time, the
# run's "output" timer (every postprocessor) and the wall time per step.
# Usage: contrib/benchmarks/energy_budget_cost.sh [build-dir] [CORE] [PERIODS]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
core=${2:-1}
periods=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
all="time series, period table, contact, energy budget, shell curves, extreme shapes, flow fields, flow fields HDF5, progress, resonance"
without=${all/energy budget, /}
for name in with without; do
  list=$all; [ $name = without ] && list=$without
  "$here/contrib/benchmarks/prm_variant.py" "$here/prm/dynamics-case-II-1.0MHz-contact.prm" \
    "$name.prm" "Forcing/Duration in periods=$periods" "Output/Postprocessors=$list" \
    "Output/Directory=out-$name"
done
declare -A best output
for repeat in 1 2 3; do
  for name in with without; do
    start=$(date +%s.%N)
    taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
      "$build/mbshell-dynamics" "$name.prm" > "$name.log" 2>&1
    seconds=$(/usr/bin/python3 -c "print($(date +%s.%N) - $start)")
    if [ -z "${best[$name]:-}" ] || /usr/bin/python3 -c "import sys; sys.exit(not $seconds < ${best[$name]})"; then
      best[$name]=$seconds
      output[$name]=$(awk -F'|' '$2 ~ /^ *output *$/ { gsub(/[ s]/, "", $4); print $4 }' "$name.log")
    fi
  done
done
steps=$(($(wc -l < out-with/timeseries.csv) - 2))
[ -s out-with/energy.csv ] && [ ! -e out-without/energy.csv ] || { echo "the variants did not differ"; exit 1; }
echo "Case II at 1.0 MHz through contact, $periods periods ($steps steps), core $core, $(git -C "$here" rev-parse --short HEAD), best of 3:"
echo
echo "| postprocessors | wall (s) | output timer (s) | wall per step (ms) |"
echo "|---|---|---|---|"
for name in with without; do
  /usr/bin/python3 -c "print('| %s | %.1f | %s | %.1f |' % ('$name' == 'with' and 'all' or 'all but the energy budget', ${best[$name]}, '${output[$name]}', 1e3 * ${best[$name]} / $steps))"
done
