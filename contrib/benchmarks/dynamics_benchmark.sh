#!/bin/bash
# Coupled-solver benchmark (not a test): the Case I sphere at 1 MHz, eps = 0.1,
# three periods, coupled flow-shell solver against the reduced model, over
# meshes, step tolerances and both linear solvers; and the wall time per
# forcing period of the dimpled Case I bubble at 0.5 MHz, eps = 0.8.
# Prints a markdown table. Usage: contrib/benchmarks/dynamics_benchmark.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build-benchmark}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMBSHELL_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j2 --target mbshell-dynamics > /dev/null
exe=$build/mbshell-dynamics
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
sphere() { # solver mesh(coarse|medium) stepping(tolerance or fixed:N) linear-solver periods dir
  local faces=16 elements=8 outer=10 first=0.05 growth=1.3
  if [ "$2" = medium ]; then faces=32; elements=16; outer=15; first=0.03; growth=1.2; fi
  local adaptive=true tol=$3 dt=1e-3
  case $3 in fixed:*) adaptive=false; tol=1e-4
    dt=$(/usr/bin/python3 -c "import math; print(2 * math.pi / ${3#fixed:})");; esac
  cat <<PRM
subsection Imperfection
  set Location = none
end
subsection Forcing
  set Type = acoustic
  set Amplitude = 0.1
  set Duration in periods = $5
end
subsection Shell
  set Number of elements = $elements
end
subsection Model
  set Solver = $1
end
subsection Mesh
  set Outer radius = $outer
  set Interface faces = $faces
  set First cell thickness = $first
  set Growth ratio = $growth
end
subsection Flow
  set Linear solver = $4
end
subsection Time stepping
  set Adaptive = $adaptive
  set Tolerance = $tol
  set Initial step = $dt
  set Maximum step = 0.1
end
subsection Output
  set Directory = $6
  set Interval in periods = 0.5
  set Test mode = true
end
PRM
}
sphere reduced coarse 1e-4 direct 3 reduced > reduced.prm
"$exe" reduced.prm > /dev/null
echo "| mesh | unknowns | stepping | linear solver | steps | Newton its/step | max abs(R - R_reduced)/R0 | wall time (s) |"
echo "|---|---|---|---|---|---|---|---|"
for mesh in coarse medium; do
  for stepping in fixed:100 fixed:200 1e-3 1e-4; do
    for solver in direct gmres; do
      sphere coupled $mesh $stepping $solver 3 run > run.prm
      start=$(date +%s.%N)
      OMP_NUM_THREADS=1 "$exe" run.prm > log 2>&1
      wall=$(echo "$(date +%s.%N) - $start" | bc)
      read -r err steps its < <(/usr/bin/python3 "$here/contrib/benchmarks/compare_radius.py" run/timeseries.csv reduced/timeseries.csv)
      n=$(sed -n 's/^coupled solver: \([0-9]*\) fluid unknowns + \([0-9]*\).*/\1 + \2/p' log)
      printf '| %s | %s | %s | %s | %s | %s | %s | %.1f |\n' "$mesh" "${n:-?}" "$stepping" "$solver" "$steps" "$its" "$err" "$wall"
    done
  done
done
# The dimpled case: one period of the shipped parameter file.
sed -e 's/Duration in periods = 10/Duration in periods = 1/' \
    -e 's#Directory *= .*#Directory = dimple#' "$here/prm/dynamics-case-I-0.5MHz.prm" > dimple.prm
start=$(date +%s.%N)
OMP_NUM_THREADS=1 "$exe" dimple.prm > dimple.log 2>&1
wall=$(echo "$(date +%s.%N) - $start" | bc)
steps=$(($(wc -l < dimple/timeseries.csv) - 2))
printf '\nDimpled Case I, 0.5 MHz, eps = 0.8 (prm/dynamics-case-I-0.5MHz.prm): %.0f s per forcing period, %s steps\n' "$wall" "$steps"
