#!/bin/bash
# The Case I frequency sweep (prm/sweep-case-I-frequency.prm: eps = 0.8,
# 15 frequencies over 0.1-2.5 MHz, 20 periods each) on two MPI ranks in
# WORK (default a temporary folder), then its small results into results/
# beside this file: sweep.csv, the sweep's parameters.prm, each run's
# periods.csv and extremes.csv, and the figures of contrib/plot_sweep.py.
# A killed sweep continues with the same command and the same WORK
# (--resume). --collect WORK only gathers the results of a finished sweep.
# Usage: studies/frequency-sweep-case-I/run.sh [WORK] | --collect WORK
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
if [ "${1:-}" = --collect ]; then
  work=$2
else
  work=${1:-$(mktemp -d)}
  "$root/contrib/setup.sh" "$root/build" Release > /dev/null
  mkdir -p "$work"
  sed "s#^\( *set Directory *=\).*#\1 sweep#" "$root/prm/sweep-case-I-frequency.prm" > "$work/sweep.prm"
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  resume=(); [ -f "$work/sweep/parameters.prm" ] && resume=(--resume)
  (cd "$work" && mpirun -np 2 "$root/build/mbshell-sweep" "${resume[@]}" sweep.prm | tee sweep.log)
  work="$work/sweep"
fi
[ -f "$work/sweep.csv" ] || { echo "no finished sweep in $work (no sweep.csv)"; exit 1; }
out="$here/results"
rm -rf "$out"; mkdir -p "$out"
cp "$work/sweep.csv" "$work/parameters.prm" "$out/"
for run in "$work"/f*MHz-eps*/; do
  name=$(basename "$run")
  mkdir -p "$out/$name"
  cp "$run/periods.csv" "$run/extremes.csv" "$out/$name/"
done
/usr/bin/python3 "$root/contrib/plot_sweep.py" "$out" > /dev/null
/usr/bin/python3 "$root/contrib/make_tables.py" "$here/README.md"
echo "$out: $(tail -n +2 "$out/sweep.csv" | wc -l) runs"
