#!/bin/bash
# What the energy budget (energy.csv) and the flow fields cost a run (not a
# test): PRM (default Case II through contact at 1.0 MHz,
# prm/dynamics-case-II-1.0MHz-contact.prm), the first PERIODS periods
# (default 2), with every postprocessor, with all but the energy budget and
# with neither the budget nor the flow fields, interleaved, best of three,
# pinned to CORE (default 1) with one BLAS thread. Prints a markdown table:
# the wall time, the run's "output" timer (every postprocessor) and the
# wall time per step.
# Usage: contrib/benchmarks/energy_budget_cost.sh [build-dir] [CORE] [PERIODS] [PRM]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
core=${2:-1}
periods=${3:-2}
prm=$(realpath "${4:-$here/prm/dynamics-case-II-1.0MHz-contact.prm}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
all="time series, period table, contact, energy budget, shell curves, extreme shapes, flow fields, flow fields HDF5, progress, resonance"
declare -A list=([with]=$all [without]=${all/energy budget, /})
list[neither]=${list[without]/flow fields, /}
names=(with without neither)
describe=([0]='all' [1]='all but the energy budget' [2]='all but the energy budget and the flow fields')
for name in "${names[@]}"; do
  "$here/contrib/benchmarks/prm_variant.py" "$prm" \
    "$name.prm" "Forcing/Duration in periods=$periods" "Output/Postprocessors=${list[$name]}" \
    "Output/Directory=out-$name"
done
declare -A best output
for repeat in 1 2 3; do
  for name in "${names[@]}"; do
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
[ -s out-with/energy.csv ] && [ ! -e out-without/energy.csv ] && [ ! -e out-neither/flow.pvd ] ||
  { echo "the variants did not differ"; exit 1; }
echo "$(basename "$prm"), $periods periods ($steps steps), core $core ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), $(git -C "$here" rev-parse --short HEAD), best of 3:"
echo
echo "| postprocessors | wall (s) | output timer (s) | wall per step (ms) |"
echo "|---|---|---|---|"
for i in "${!names[@]}"; do
  name=${names[$i]}
  /usr/bin/python3 -c "print('| %s | %.1f | %s | %.1f |' % ('${describe[$i]}', ${best[$name]}, '${output[$name]}', 1e3 * ${best[$name]} / $steps))"
done
