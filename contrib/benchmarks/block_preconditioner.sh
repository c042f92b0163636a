#!/bin/bash
# Block preconditioner benchmark (not a test): GMRES iterations per Newton
# iteration and wall time of the block solver against the direct ones (KLU,
# MUMPS) on the pulsating sphere over refinements 0..R, on one core or on
# N ranks. Usage: contrib/benchmarks/block_preconditioner.sh [R [N [build-dir]]]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
refinements=${1:-3}
ranks=${2:-1}
build=${3:-$here/build-benchmark}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMBSHELL_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j2 --target block_preconditioner > /dev/null
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
if [ "$ranks" = 1 ]; then
  "$build/block_preconditioner" "$refinements"
else
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    mpirun -np "$ranks" "$build/block_preconditioner" "$refinements"
fi
