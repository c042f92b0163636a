#!/bin/bash
# Work-precision study of the static Case I study (prm/static-case-I.prm,
# doc/benchmarks.md): the error of every located critical eps against wall time, for
# the number of shell elements, the largest continuation step and the
# location tolerance. Not a test. Each run is pinned to one core
# (taskset -c $CORE, default 1) with one BLAS thread and timed as the best of
# $REPEAT runs (default 3: the host's load makes single timings noisy). The
# reference is 128 elements, steps of 0.02 and a location tolerance of 1e-9.
# Run folders go to $WORK (default /tmp/mbshell-wp-static); RESULTS and
# FIGURES redirect the table and the plot (default doc/results, doc/figures).
#
# Usage: contrib/benchmarks/static_work_precision.sh   (about 5 min)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$here/build-benchmark}
work=${WORK:-/tmp/mbshell-wp-static}
core=${CORE:-1}
repeat=${REPEAT:-3}
results=${RESULTS:-$here/doc/results}
figures=${FIGURES:-$here/doc/figures}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 --target mbshell-static > /dev/null
mkdir -p "$work"
cd "$work"

run() { # name elements max-step location-tolerance
  local name=$1
  "$here/contrib/benchmarks/prm_variant.py" "$here/prm/static-case-I.prm" \
    "$name.prm" "Shell/Number of elements=$2" "Continuation/Maximum step=$3" \
    "Continuation/Location tolerance=$4" "Output/Directory=out-$name" > /dev/null
  local best=inf
  for ((i = 0; i < repeat; ++i)); do
    local start end
    start=$(date +%s.%N)
    taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
      "$build/mbshell-static" "$name.prm" > "$name.log" 2>&1
    end=$(date +%s.%N)
    best=$(/usr/bin/python3 -c "print(min(float('$best'), $end - $start))")
  done
  echo "$best" > "out-$name/wall_time"
  echo "$name: $best s"
}

REPEAT=1 run reference 128 0.02 1e-9
runs=(e64-s0.02 e64-s0.05 e64-s0.1 e32-s0.05 e48-s0.05 e96-s0.05
      e64-s0.05-t1e-5 e48-s0.05-t1e-5)
run e64-s0.02 64 0.02 1e-7
run e64-s0.05 64 0.05 1e-7
run e64-s0.1 64 0.1 1e-7
run e32-s0.05 32 0.05 1e-7
run e48-s0.05 48 0.05 1e-7
run e96-s0.05 96 0.05 1e-7
run e64-s0.05-t1e-5 64 0.05 1e-5
run e48-s0.05-t1e-5 48 0.05 1e-5
mkdir -p "$results" "$figures"
/usr/bin/python3 "$here/contrib/benchmarks/static_work_precision.py" \
  out-reference "${runs[@]/#/out-}" \
  --csv "$results/work-precision-static.csv" \
  --png "$figures/work-precision-static.png"
