#!/bin/bash
# The block preconditioner against the chord iteration on the coupled bubble
# (not a test): the peak prm over its first 0.1 periods with the liquid mesh
# refined 0..R times, each solver on N ranks, one after the other; prints the
# liquid unknowns, the iterations and the timed sections of every run.
# Usage: contrib/benchmarks/coupled_block.sh [R [N [work-dir]]]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
refinements=${1:-2}
ranks=${2:-1}
work=$(realpath -m "${3:-/tmp/coupled-block}")
mkdir -p "$work"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for r in $(seq 0 "$refinements"); do
  for solver in block chord; do
    run=$work/$solver-r$r-np$ranks
    /usr/bin/python3 "$here/contrib/benchmarks/prm_variant.py" \
      "$here/prm/dynamics-case-I-1.7MHz-peak.prm" "$run.prm" \
      "Forcing/Duration in periods=0.1" "Flow/Linear solver=$solver" \
      "Mesh/Global refinements=$r" "Output/Directory=$run"
    mpirun -np "$ranks" "$here/build/mbshell-dynamics" "$run.prm" > "$run.log"
    echo "== $solver, $r refinements, $ranks ranks: V/V0 at the end" \
      "$(tail -1 "$run/timeseries.csv" | cut -d, -f3)"
    grep -E "unknowns|^work:|Total wallclock|flow assembly|flow linear solve|mesh motion " "$run.log"
  done
done
