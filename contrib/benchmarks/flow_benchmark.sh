#!/bin/bash
# Flow solver benchmark (not a test): the pulsating sphere over meshes, step
# tolerances and both linear solvers; prints a table and the time breakdown.
# Usage: contrib/benchmarks/flow_benchmark.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build-benchmark}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMBSHELL_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j2 --target flow_pulsating > /dev/null
OMP_NUM_THREADS=1 "$build/flow_pulsating"
